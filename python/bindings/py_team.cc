// Teams written in Python (class MyTeam(pitchlab.Team): def decide(self, view): ...),
// registered by name so that any run can play them: register_team("mine", MyTeam)
// adds the strategy "mine" to the registry (strategies/core/registry.h), whose factory
// makes a MyTeam() and wraps it in a PyTeam, the C++ Team the engine calls.
//
// The GIL: games are played on TBB workers while the calling thread waits with the GIL
// released (every binding that plays games releases it), so each PyTeam takes the GIL
// for each call into Python (creation, reset, decide, deletion). Python teams' decisions
// are therefore serialised; the C++ side of their games runs in parallel.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <mutex>

#include "python/bindings/bindings.h"
#include "strategies/core/registry.h"

namespace pitchlab::python {
namespace py = pybind11;
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The Python classes registered, by name. Never deleted: it must not outlive the
// interpreter's finalisation by running Python destructors after it.
std::map<std::string, py::object>& Classes() {
  static auto* classes = new std::map<std::string, py::object>;
  return *classes;
}
std::mutex& ClassesMutex() {
  static std::mutex mutex;
  return mutex;
}

const ParamTable& NoParams() {
  static const ParamTable table;
  return table;
}

class PyTeam : public Strategy {
 public:
  PyTeam(const ParamValues& values, py::object team, std::string name)
      : Strategy(values), team_(std::move(team)), name_(std::move(name)) {}
  ~PyTeam() override {
    py::gil_scoped_acquire gil;
    team_ = py::object();
  }

  void Reset(std::uint64_t seed) override {
    py::gil_scoped_acquire gil;
    try {
      if (py::hasattr(team_, "reset")) team_.attr("reset")(seed);
    } catch (py::error_already_set& e) {
      RethrowPythonError("python team '" + name_ + "' reset", e);
    }
  }

  TeamCommand Decide(const TeamView& view) override {
    py::gil_scoped_acquire gil;
    TeamCommand cmd;
    try {
      py::object out = team_.attr("decide")(PyView(view));
      const auto wheels = DoubleArray::ensure(out);
      if (!wheels || wheels.size() != 2 * kRobotsPerTeam) {
        throw std::runtime_error(
            "python team '" + name_ +
            "' decide: must return 5 x 2 wheel speeds (normalised to "
            "[-1, 1]), got " +
            std::string(py::str(out)));
      }
      const double* p = wheels.data();
      // A NaN or an infinity is no command: the team forfeits, as a C++ plugin does
      // (strategies/foreign/plugin/plugin_team.cc), never plays on with a made-up 0.
      for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
        if (std::isfinite(p[i])) continue;
        throw TeamFailure(fmt::format(
            "python team '{}' decide returned a wheel speed that is not a finite number "
            "(robot {}, {} wheel = {})",
            name_, i / 2, i % 2 == 0 ? "left" : "right", p[i]));
      }
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        auto scaled = [&](double v) {
          v = v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
          return v * view.max_wheel_speed;
        };
        cmd.wheels[r] = {scaled(p[2 * r]), scaled(p[2 * r + 1])};
      }
    } catch (py::error_already_set& e) {
      RethrowPythonError("python team '" + name_ + "' decide", e);
    }
    return cmd;
  }

 private:
  py::object team_;
  std::string name_;
};

std::unique_ptr<Strategy> MakePyTeam(const std::string& name, const ParamValues& values) {
  py::gil_scoped_acquire gil;
  py::object cls;
  {
    std::lock_guard<std::mutex> lock(ClassesMutex());
    cls = Classes().at(name);
  }
  try {
    return std::make_unique<PyTeam>(values, cls(), name);
  } catch (py::error_already_set& e) {
    RethrowPythonError("python team '" + name + "' construction", e);
  }
}

}  // namespace

void BindTeams(py::module_& m) {
  m.def(
      "register_team",
      [](const std::string& name, py::object cls, const std::string& summary) {
        std::lock_guard<std::mutex> lock(ClassesMutex());
        const bool known = Classes().count(name) > 0;
        if (!known && FindStrategy(name) != nullptr) {
          throw py::value_error("'" + name +
                                "' is a registered C++ strategy; choose "
                                "another name");
        }
        if (!known) {
          RegisterStrategy(StrategyInfo{
              name,
              summary.empty() ? "a team written in Python" : summary,
              &NoParams(),
              [name](const ParamValues& values) { return MakePyTeam(name, values); },
              {},
              {}});
        }
        Classes()[name] = std::move(cls);
      },
      py::arg("name"), py::arg("cls"), py::arg("summary") = "",
      "Registers the Python team class `cls` as the strategy `name` (an identifier), so "
      "that `name` is an entrant spec for match, tournament and tuning runs. "
      "Registering the same name again replaces the class. Register before a run "
      "starts, never while one plays.");
  m.def("registered_strategies", [] {
    std::vector<std::string> names;
    for (const StrategyInfo* info : RegisteredStrategies()) names.push_back(info->name);
    return names;
  });
}

}  // namespace pitchlab::python
