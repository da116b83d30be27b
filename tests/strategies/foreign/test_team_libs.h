// The test teams built from tests/strategies/foreign/libs/ (tests/CMakeLists.txt) and the
// spec that plays one, shared by the loader's isolation and tournament tests.
#pragma once

#include <string>

namespace pitchlab::testing {

// The library of test team `name` (test_team.c's behaviour), e.g. "segfault".
inline std::string TeamLib(const std::string& name) {
  return std::string(PITCHLAB_TEST_TEAMS_DIR) + "/team_" + name + ".so";
}

// simurosot(lib="LIB"ARGS): `args` starts with a comma, e.g. ",isolate=none".
inline std::string Spec(const std::string& lib, const std::string& args = "") {
  return "simurosot(lib=\"" + lib + "\"" + args + ")";
}

}  // namespace pitchlab::testing
