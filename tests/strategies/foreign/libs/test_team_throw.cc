// A test team (tests/strategies/foreign/libs/test_team.c) written in C++ that throws an
// int, not a std::exception, out of Strategy at call 30.
#include <cstdlib>

#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

namespace {
struct TeamData {
  long calls = 0;
};

// A static, not `new`: a library that failed gets no Destroy (team_library.h), so what
// Create allocated would be left to LeakSanitizer in the in-process tests; every team
// has its own copy of the library, so this static is its own.
TeamData g_data;
}  // namespace

extern "C" SIMUROSOT_EXPORT void Create(Environment* env) {
  g_data = TeamData{};
  env->userData = &g_data;
}

extern "C" SIMUROSOT_EXPORT void Destroy(Environment* env) { env->userData = nullptr; }

extern "C" SIMUROSOT_EXPORT void Strategy(Environment* env) {
  TeamData* data = static_cast<TeamData*>(env->userData);
  if (++data->calls == 30) throw 42;
  for (Robot& r : env->home) {
    r.velocityLeft = 50;
    r.velocityRight = 60;
  }
}
