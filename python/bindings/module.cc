// PYBIND11_MODULE(_pitchlab): the compiled core of the `pitchlab` package.
#include <pybind11/pybind11.h>

#include "base/rng.h"
#include "python/bindings/bindings.h"
#include "python/env_core.h"

namespace pitchlab::python {

void RethrowPythonError(const std::string& where, pybind11::error_already_set& e) {
  throw std::runtime_error(where + ": " + e.what());
}

}  // namespace pitchlab::python

PYBIND11_MODULE(_pitchlab, m) {
  namespace py = pybind11;
  using namespace pitchlab;
  m.doc() = "pitchlab's compiled core; use the `pitchlab` package";
  m.attr("OBS_SIZE") = python::kObsSize;
  m.attr("ACTION_SIZE") = python::kActionSize;
  m.attr("ROBOTS_PER_TEAM") = kRobotsPerTeam;
  m.def("seed_for", &SeedFor, py::arg("seed"), py::arg("index"),
        "The seed derivation every run uses (base/rng.h): the seed of pair k of a "
        "run with seed S is seed_for(S, k); a match gives its home team "
        "seed_for(seed, 2) and its away team seed_for(seed, 3).");
  python::BindView(m);
  python::BindEnv(m);
  python::BindTeams(m);
  python::BindRuns(m);
  python::BindReplay(m);
}
