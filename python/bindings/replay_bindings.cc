// pitchlab.read_replay / pitchlab.Replay: a replay file (engine/replay.h) as numpy
// arrays, one row per tick, in the world frame (home attacks +x in the first half), the
// stored (quantised) values: positions beside velocities.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <string>

#include "engine/replay_codec.h"
#include "experiments/run/replays/checked_replay.h"
#include "python/bindings/bindings.h"

namespace pitchlab::python {
namespace py = pybind11;
namespace {

struct PyReplay {
  Replay replay;
};

using Ticks = std::vector<TickRecord>;

// A (K, ...) float64 array of `per_tick` values a tick, filled by `fill(tick, out)`.
template <typename Fill>
py::array_t<double> PerTick(const Ticks& ticks, std::vector<py::ssize_t> shape,
                            py::ssize_t per_tick, Fill fill) {
  shape.insert(shape.begin(), static_cast<py::ssize_t>(ticks.size()));
  py::array_t<double> out(shape);
  double* p = out.mutable_data();
  for (const TickRecord& t : ticks) {
    fill(t, p);
    p += per_tick;
  }
  return out;
}

py::array_t<double> Ball(const Ticks& ticks) {
  return PerTick(ticks, {2}, 2, [](const TickRecord& t, double* p) {
    p[0] = t.ball.x;
    p[1] = t.ball.y;
  });
}

py::object BallVel(const Replay& r) {
  if (!r.HasVelocities()) return py::none();
  return PerTick(r.ticks, {2}, 2, [](const TickRecord& t, double* p) {
    p[0] = t.ball_vel.x;
    p[1] = t.ball_vel.y;
  });
}

constexpr py::ssize_t kRobotValuesPerTick = kTeams * kRobotsPerTeam * 3;

py::array_t<double> Robots(const Ticks& ticks) {
  return PerTick(ticks, {kTeams, kRobotsPerTeam, 3}, kRobotValuesPerTick,
                 [](const TickRecord& t, double* p) {
                   for (int team = 0; team < kTeams; ++team) {
                     for (int r = 0; r < kRobotsPerTeam; ++r) {
                       *p++ = t.robot_pos[team][r].x;
                       *p++ = t.robot_pos[team][r].y;
                       *p++ = t.robot_heading[team][r];
                     }
                   }
                 });
}

py::object RobotVel(const Replay& r) {
  if (!r.HasVelocities()) return py::none();
  return PerTick(r.ticks, {kTeams, kRobotsPerTeam, 3}, kRobotValuesPerTick,
                 [](const TickRecord& t, double* p) {
                   for (int team = 0; team < kTeams; ++team) {
                     for (int k = 0; k < kRobotsPerTeam; ++k) {
                       *p++ = t.robot_vel[team][k].x;
                       *p++ = t.robot_vel[team][k].y;
                       *p++ = t.robot_angular_vel[team][k];
                     }
                   }
                 });
}

// A (K,) or (K, n) integer array of `get(tick)`'s values.
template <typename T, typename Get>
py::array_t<T> Column(const Ticks& ticks, py::ssize_t n, Get get) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(ticks.size())};
  if (n > 1) shape.push_back(n);
  py::array_t<T> out(shape);
  T* p = out.mutable_data();
  for (const TickRecord& t : ticks) {
    get(t, p);
    p += n;
  }
  return out;
}

// The header as the JSON-lines export's first line has it (ReplayHeaderToJson).
py::object Header(const Replay& r) {
  return py::module_::import("json").attr("loads")(
      ReplayHeaderToJson(r.header, r.version).dump());
}

}  // namespace

void BindReplay(py::module_& m) {
  py::class_<PyReplay>(m, "Replay",
                       "A replay file's ticks as numpy arrays (read_replay), one row per "
                       "tick, world frame, "
                       "the values the file stores. Units: m, m/s, rad, rad/s, s.")
      .def_property_readonly("version",
                             [](const PyReplay& r) { return r.replay.version; })
      .def_property_readonly(
          "has_velocities", [](const PyReplay& r) { return r.replay.HasVelocities(); },
          "True from version 4 on; without velocities ball_vel and robot_vel are None")
      .def_property_readonly("header", [](const PyReplay& r) { return Header(r.replay); })
      .def_property_readonly("match_hash",
                             [](const PyReplay& r) {
                               char hash[17];
                               std::snprintf(
                                   hash, sizeof hash, "%016llx",
                                   static_cast<unsigned long long>(r.replay.match_hash));
                               return std::string(hash);
                             })
      .def("__len__", [](const PyReplay& r) { return r.replay.ticks.size(); })
      .def_property_readonly(
          "tick",
          [](const PyReplay& r) {
            return Column<std::int64_t>(
                r.replay.ticks, 1,
                [](const TickRecord& t, std::int64_t* p) { *p = t.tick; });
          })
      .def_property_readonly(
          "time",
          [](const PyReplay& r) {
            return PerTick(r.replay.ticks, {}, 1,
                           [](const TickRecord& t, double* p) { *p = t.time; });
          },
          "(K,) float64: the match clock (s)")
      .def_property_readonly(
          "half",
          [](const PyReplay& r) {
            return Column<std::uint8_t>(
                r.replay.ticks, 1,
                [](const TickRecord& t, std::uint8_t* p) { *p = t.half; });
          })
      .def_property_readonly(
          "game_state",
          [](const PyReplay& r) {
            return Column<std::uint8_t>(r.replay.ticks, 1,
                                        [](const TickRecord& t, std::uint8_t* p) {
                                          *p = static_cast<std::uint8_t>(t.game_state);
                                        });
          },
          "(K,) uint8: 0 play, 1 free ball, 2 kick-off, 3 penalty, 4 free kick, 5 goal "
          "kick")
      .def_property_readonly(
          "score",
          [](const PyReplay& r) {
            return Column<std::uint8_t>(r.replay.ticks, kTeams,
                                        [](const TickRecord& t, std::uint8_t* p) {
                                          p[0] = t.score[kHome];
                                          p[1] = t.score[kAway];
                                        });
          },
          "(K, 2) uint8: home, away, before the tick's call")
      .def_property_readonly(
          "ball", [](const PyReplay& r) { return Ball(r.replay.ticks); },
          "(K, 2) float64: x, y (m)")
      .def_property_readonly(
          "ball_vel", [](const PyReplay& r) { return BallVel(r.replay); },
          "(K, 2) float64: vx, vy (m/s); None without velocities")
      .def_property_readonly(
          "robots", [](const PyReplay& r) { return Robots(r.replay.ticks); },
          "(K, 2, 5, 3) float64: [tick, team (0 home, 1 away), robot, (x, y, heading)] "
          "(m, rad)")
      .def_property_readonly(
          "robot_vel", [](const PyReplay& r) { return RobotVel(r.replay); },
          "(K, 2, 5, 3) float64: [tick, team, robot, (vx, vy, angular velocity)] "
          "(m/s, rad/s); None without velocities")
      .def("__repr__", [](const PyReplay& r) {
        return "<pitchlab.Replay version " + std::to_string(r.replay.version) + ", " +
               std::to_string(r.replay.ticks.size()) + " ticks, " +
               r.replay.header.home_name + " v " + r.replay.header.away_name + ">";
      });

  m.def(
      "read_replay",
      [](const std::string& path, bool verify) {
        PyReplay r;
        {
          py::gil_scoped_release release;
          r.replay = ReadCheckedReplay(path, verify);
        }
        return r;
      },
      py::arg("path"), py::arg("verify") = false,
      "Reads a replay file as `pitchlab replay` does (its CRC-32 checked; with "
      "verify=True the match is also played again from its header and must agree); "
      "raises RuntimeError naming the file and what is wrong.");
}

}  // namespace pitchlab::python
