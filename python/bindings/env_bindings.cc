// The environment's core for pitchlab.Env / pitchlab.VectorEnv (python/pitchlab/env.py):
// Game (one match, one side driven), Batch (n of them on TBB, the GIL released), the
// C++ strategies as Python objects (Strategy) and one match played by the runner's own
// PlayGame (play_match), the reference the environment is checked against.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdio>

#include "engine/match_config_fields.h"
#include "experiments/run/play_game.h"
#include "experiments/run/stream/game_stream.h"
#include "python/bindings/bindings.h"
#include "python/env_core.h"

namespace pitchlab::python {
namespace py = pybind11;
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

MatchConfig ConfigFrom(const std::vector<std::string>& settings) {
  MatchConfig config;
  std::vector<MatchSetting> parsed;
  for (const std::string& s : settings) parsed.push_back(ParseMatchAssignment(s));
  ApplyMatchSettings(config, parsed);
  ValidateMatchConfig(config);
  return config;
}

std::string HashText(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

// A team index as the driven team sees it.
py::object Side(int team, int us) {
  if (team < 0) return py::none();
  return py::str(team == us ? "us" : "them");
}

py::object CallDict(const std::optional<Call>& call, int us) {
  if (!call) return py::none();
  py::dict d;
  d["kind"] = CallKindName(call->kind);
  d["team"] = Side(call->team, us);
  d["foul"] = call->foul == FoulKind::kNone
                  ? py::object(py::none())
                  : py::object(py::str(FoulKindName(call->foul)));
  d["own_goal"] = call->own_goal;
  d["restart"] = RestartKindName(call->restart);
  d["restart_team"] = Side(call->restart_team, us);
  d["rule"] = CallRuleName(call->rule);
  return d;
}

py::dict ResultDict(const MatchResult& r) {
  py::dict d;
  d["score"] = py::make_tuple(r.score[kHome], r.score[kAway]);
  d["hash"] = HashText(r.hash);
  d["ticks"] = r.ticks;
  if (r.forfeit) {
    d["forfeit"] = py::dict(py::arg("team") = r.forfeit->team == kHome ? "home" : "away",
                            py::arg("tick") = r.forfeit->tick,
                            py::arg("reason") = r.forfeit->reason);
  } else {
    d["forfeit"] = py::none();
  }
  return d;
}

const double* CheckedActions(const DoubleArray& a, py::ssize_t rows) {
  if (a.size() != rows * kActionSize) {
    throw py::value_error("action: expected " + std::to_string(rows * kActionSize) +
                          " values (" + (rows > 1 ? std::to_string(rows) + " x " : "") +
                          "5 robots x 2 wheels), got " + std::to_string(a.size()));
  }
  return a.data();
}

std::shared_ptr<const GameSetup> MakeSetup(const std::string& opponent,
                                           const std::string& control,
                                           const std::vector<std::string>& settings,
                                           const std::string& units) {
  auto setup = std::make_shared<GameSetup>();
  setup->match = ConfigFrom(settings);
  setup->opponent = DefineStrategy(opponent);
  if (control != "home" && control != "away") {
    throw py::value_error("control must be 'home' or 'away', got '" + control + "'");
  }
  setup->side = control == "home" ? kHome : kAway;
  if (units != "normalised" && units != "m/s") {
    throw py::value_error("action_units must be 'normalised' or 'm/s', got '" + units +
                          "'");
  }
  setup->normalised = units == "normalised";
  return setup;
}

class PyStrategy {
 public:
  explicit PyStrategy(const std::string& spec) : team_(MakeStrategy(spec)) {}
  void Reset(std::uint64_t seed) { team_->Reset(seed); }
  py::array_t<double> Decide(const PyView& v, bool normalised) {
    const TeamCommand c = team_->Decide(v.view);
    py::array_t<double> out({kRobotsPerTeam, 2});
    double* p = out.mutable_data();
    const double scale = normalised ? 1.0 / v.view.max_wheel_speed : 1.0;
    for (const WheelCommand& w : c.wheels) {
      *p++ = w.left * scale;
      *p++ = w.right * scale;
    }
    return out;
  }
  std::string Name() const { return team_->Name(); }

 private:
  std::unique_ptr<Strategy> team_;
};

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<GameSetup, std::shared_ptr<GameSetup>>(m, "GameSetup")
      .def(py::init([](const std::string& opponent, const std::string& control,
                       const std::vector<std::string>& settings,
                       const std::string& units) {
             return std::const_pointer_cast<GameSetup>(
                 MakeSetup(opponent, control, settings, units));
           }),
           py::arg("opponent"), py::arg("control"), py::arg("settings"),
           py::arg("action_units"))
      .def_property_readonly("opponent",
                             [](const GameSetup& s) { return s.opponent->canonical; })
      .def_property_readonly(
          "max_wheel_speed",
          [](const GameSetup& s) { return s.match.robot.max_wheel_speed; })
      .def_property_readonly("field_length",
                             [](const GameSetup& s) { return s.match.field.length; })
      .def_property_readonly("field_width",
                             [](const GameSetup& s) { return s.match.field.width; })
      .def_property_readonly("dt", [](const GameSetup& s) { return s.match.Dt(); })
      .def_property_readonly(
          "ticks", [](const GameSetup& s) { return 2 * s.match.TicksPerHalf(); })
      .def_property_readonly("side", [](const GameSetup& s) { return s.side; });

  py::class_<ControlledGame>(m, "Game")
      .def(py::init([](std::shared_ptr<GameSetup> s) {
        return std::make_unique<ControlledGame>(std::move(s));
      }))
      .def("reset",
           [](ControlledGame& g, std::uint64_t seed) {
             {
               py::gil_scoped_release release;
               g.Reset(seed);
             }
             py::array_t<float> obs(kObsSize);
             WriteObservation(g.View(), obs.mutable_data());
             return obs;
           })
      .def("step",
           [](ControlledGame& g, const DoubleArray& action) {
             if (!g.started()) throw py::value_error("step() before reset()");
             const double* a = CheckedActions(action, 1);
             StepOutcome o;
             {
               py::gil_scoped_release release;
               o = g.Step(a);
             }
             py::array_t<float> obs(kObsSize);
             WriteObservation(g.View(), obs.mutable_data());
             return py::make_tuple(obs, o.goals_for, o.goals_against, o.terminated,
                                   CallDict(o.call, g.setup().side));
           })
      .def("view", [](ControlledGame& g) { return PyView(g.View()); })
      .def("result", [](const ControlledGame& g) { return ResultDict(g.Result()); })
      .def_property_readonly("seed", &ControlledGame::seed)
      .def_property_readonly("finished", &ControlledGame::finished);

  py::class_<GameBatch>(m, "Batch")
      .def(py::init([](std::shared_ptr<GameSetup> s, int n) {
        if (n < 1) throw py::value_error("n must be at least 1");
        return std::make_unique<GameBatch>(std::move(s), n);
      }))
      .def_property_readonly("size", &GameBatch::size)
      .def("reset",
           [](GameBatch& b, const std::vector<std::uint64_t>& seeds) {
             if (static_cast<int>(seeds.size()) != b.size()) {
               throw py::value_error("reset: one seed per game");
             }
             py::array_t<float> obs({b.size(), kObsSize});
             float* p = obs.mutable_data();
             {
               py::gil_scoped_release release;
               b.Reset(seeds, p);
             }
             return obs;
           })
      .def(
          "step",
          [](GameBatch& b, const DoubleArray& actions) {
            const double* a = CheckedActions(actions, b.size());
            py::array_t<float> obs({b.size(), kObsSize}), final_obs({b.size(), kObsSize});
            float* po = obs.mutable_data();
            float* pf = final_obs.mutable_data();
            std::vector<StepOutcome> outcomes;
            std::vector<std::optional<MatchResult>> results;
            {
              py::gil_scoped_release release;
              b.Step(a, po, pf, outcomes, results);
            }
            py::array_t<std::int32_t> goals({b.size(), 2});
            py::array_t<bool> terminated(b.size());
            auto g = goals.mutable_unchecked<2>();
            auto t = terminated.mutable_unchecked<1>();
            py::list calls, finals;
            const int side = b.game(0).setup().side;
            for (int i = 0; i < b.size(); ++i) {
              g(i, 0) = outcomes[i].goals_for;
              g(i, 1) = outcomes[i].goals_against;
              t(i) = outcomes[i].terminated;
              calls.append(CallDict(outcomes[i].call, side));
              finals.append(results[i] ? py::object(ResultDict(*results[i]))
                                       : py::object(py::none()));
            }
            return py::make_tuple(obs, final_obs, goals, terminated, calls, finals);
          })
      .def("view", [](GameBatch& b, int i) { return PyView(b.game(i).View()); })
      .def("result", [](GameBatch& b, int i) { return ResultDict(b.game(i).Result()); })
      .def("seed", [](GameBatch& b, int i) { return b.game(i).seed(); });

  py::class_<PyStrategy>(m, "Strategy",
                         "A registered strategy (C++ or Python) as a Python object: "
                         "Strategy('chaser(kick_speed=2.5)')")
      .def(py::init<const std::string&>(), py::arg("spec"))
      .def("reset", &PyStrategy::Reset, py::arg("seed"))
      .def("decide", &PyStrategy::Decide, py::arg("view"), py::arg("normalised") = true,
           "wheel speeds (5, 2): normalised to max_wheel_speed, or m/s")
      .def_property_readonly("name", &PyStrategy::Name);

  m.def(
      "play_match",
      [](const std::string& home, const std::string& away, std::uint64_t seed,
         const std::vector<std::string>& settings) {
        Job job;
        job.home = MakeEntrant(home);
        job.away = MakeEntrant(away);
        job.match = std::make_shared<const MatchConfig>(ConfigFrom(settings));
        job.seed = seed;
        std::string line;
        {
          py::gil_scoped_release release;
          line = GameJson(job, PlayGame(job).result).dump();
        }
        return line;
      },
      py::arg("home"), py::arg("away"), py::arg("seed"), py::arg("settings"),
      "One game played by the runner (PlayGame), as its games.jsonl line (JSON text)");
}

}  // namespace pitchlab::python
