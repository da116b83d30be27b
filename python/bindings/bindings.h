// The compiled core of the Python package `pitchlab` (module pitchlab._pitchlab); the
// package itself (python/pitchlab/) adds the gymnasium-style wrappers, the reward terms,
// read_games and read_replay. One Bind function per file.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "engine/team.h"

namespace pitchlab::python {

// A TeamView that owns its field (the view a Python team or policy holds may outlive
// the match it came from).
struct PyView {
  TeamView view;
  FieldGeometry field;
  explicit PyView(const TeamView& v) : view(v), field(*v.field) { view.field = &field; }
  PyView(const PyView& o) : view(o.view), field(o.field) { view.field = &field; }
  PyView& operator=(const PyView&) = delete;
};

// A Python exception as a C++ one, its message and traceback kept (call with the GIL
// held; what the runners rethrow reaches Python as RuntimeError).
[[noreturn]] void RethrowPythonError(const std::string& where,
                                     pybind11::error_already_set& e);

void BindView(pybind11::module_& m);    // view_bindings.cc
void BindEnv(pybind11::module_& m);     // env_bindings.cc
void BindTeams(pybind11::module_& m);   // py_team.cc
void BindRuns(pybind11::module_& m);    // run_bindings.cc
void BindReplay(pybind11::module_& m);  // replay_bindings.cc

}  // namespace pitchlab::python
