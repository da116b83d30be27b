// A test team (tests/strategies/libs/test_team.c) written in C++ that throws an int,
// not a std::exception, out of Strategy at call 30.
#include <cstdlib>

#include "strategies/simurosot/sdk/simurosot_api.h"

namespace {
struct TeamData {
  long calls = 0;
};
}  // namespace

extern "C" SIMUROSOT_EXPORT void Create(Environment* env) {
  env->userData = new TeamData;
}

extern "C" SIMUROSOT_EXPORT void Destroy(Environment* env) {
  delete static_cast<TeamData*>(env->userData);
  env->userData = nullptr;
}

extern "C" SIMUROSOT_EXPORT void Strategy(Environment* env) {
  TeamData* data = static_cast<TeamData*>(env->userData);
  if (++data->calls == 30) throw 42;
  for (Robot& r : env->home) {
    r.velocityLeft = 50;
    r.velocityRight = 60;
  }
}
