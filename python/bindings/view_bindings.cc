// pitchlab.View: what a team sees at one tick (engine/team.h TeamView), in its own
// frame (it attacks towards +x), as numbers and numpy arrays made on demand.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "python/bindings/bindings.h"
#include "python/env_core.h"

namespace pitchlab::python {
namespace py = pybind11;
namespace {

// Robots as a (5, 6) array: x, y, heading, vx, vy, angular velocity.
py::array_t<double> Bodies(const std::array<BodyState, kRobotsPerTeam>& bodies) {
  py::array_t<double> out({kRobotsPerTeam, kBodyValues});
  double* p = out.mutable_data();
  for (const BodyState& b : bodies) {
    *p++ = b.pos.x;
    *p++ = b.pos.y;
    *p++ = b.heading;
    *p++ = b.vel.x;
    *p++ = b.vel.y;
    *p++ = b.angular_vel;
  }
  return out;
}

}  // namespace

void BindView(py::module_& m) {
  py::class_<PyView>(m, "View",
                     "What a team sees at one tick, in its own frame (it attacks towards "
                     "+x; its goal is at x = -length/2). Units: m, m/s, rad, s.")
      .def_property_readonly("tick", [](const PyView& v) { return v.view.tick; })
      .def_property_readonly("time", [](const PyView& v) { return v.view.time; })
      .def_property_readonly("half", [](const PyView& v) { return v.view.half; })
      .def_property_readonly("half_duration",
                             [](const PyView& v) { return v.view.half_duration; })
      .def_property_readonly("dt", [](const PyView& v) { return v.view.dt; })
      .def_property_readonly(
          "game_state", [](const PyView& v) { return GameStateName(v.view.game_state); },
          "'play', 'free_ball', 'place_kick', 'penalty_kick', 'free_kick', 'goal_kick'")
      .def_property_readonly("restart_owner",
                             [](const PyView& v) {
                               switch (v.view.restart_owner) {
                                 case RestartOwner::kUs:
                                   return "us";
                                 case RestartOwner::kThem:
                                   return "them";
                                 case RestartOwner::kAnyone:
                                   break;
                               }
                               return "anyone";
                             })
      .def_property_readonly("our_score",
                             [](const PyView& v) { return v.view.our_score; })
      .def_property_readonly("their_score",
                             [](const PyView& v) { return v.view.their_score; })
      .def_property_readonly(
          "us", [](const PyView& v) { return Bodies(v.view.us); },
          "(5, 6) float64: x, y, heading, vx, vy, angular velocity; "
          "row 0 is the goalkeeper")
      .def_property_readonly(
          "them", [](const PyView& v) { return Bodies(v.view.them); },
          "(5, 6) float64, as `us`")
      .def_property_readonly(
          "ball",
          [](const PyView& v) {
            py::array_t<double> out(4);
            double* p = out.mutable_data();
            p[0] = v.view.ball.pos.x;
            p[1] = v.view.ball.pos.y;
            p[2] = v.view.ball.vel.x;
            p[3] = v.view.ball.vel.y;
            return out;
          },
          "(4,) float64: x, y, vx, vy")
      .def_property_readonly(
          "observation",
          [](const PyView& v) {
            py::array_t<float> out(kObsSize);
            WriteObservation(v.view, out.mutable_data());
            return out;
          },
          "the flat float32 observation pitchlab.Env gives (layout: python/README.md)")
      .def_property_readonly("field_length",
                             [](const PyView& v) { return v.field.length; })
      .def_property_readonly("field_width", [](const PyView& v) { return v.field.width; })
      .def_property_readonly("goal_width",
                             [](const PyView& v) { return v.field.goal_width; })
      .def_property_readonly("robot_size",
                             [](const PyView& v) { return v.view.robot_size; })
      .def_property_readonly("ball_radius",
                             [](const PyView& v) { return v.view.ball_radius; })
      .def_property_readonly("max_wheel_speed",
                             [](const PyView& v) { return v.view.max_wheel_speed; })
      .def_property_readonly("wheel_track",
                             [](const PyView& v) { return v.view.wheel_track; })
      .def("__repr__", [](const PyView& v) {
        return "<pitchlab.View tick=" + std::to_string(v.view.tick) +
               " score=" + std::to_string(v.view.our_score) + ":" +
               std::to_string(v.view.their_score) + " " +
               GameStateName(v.view.game_state) + ">";
      });
}

}  // namespace pitchlab::python
