// A C++ plugin (strategies/foreign/plugin/plugin_sdk.h) that fails on purpose, for the
// plugin loader's isolation tests: built once per behaviour (tests/CMakeLists.txt),
// chosen by one constant. Until it fails it drives every robot forward at `speed`.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "strategies/foreign/plugin/plugin_sdk.h"

namespace {

const pitchlab::ParamTable& Params() {
  static const pitchlab::ParamTable t =
      pitchlab::ParamTable().Double("speed", 0.5, 0.0, 2.9, "m/s", "every robot's speed");
  return t;
}

class FailingTeam : public pitchlab::Strategy {
 public:
  explicit FailingTeam(const pitchlab::ParamValues& p)
      : Strategy(p), speed_(p.GetDouble("speed")) {}
  void Reset(std::uint64_t) override {}
  pitchlab::TeamCommand Decide(const pitchlab::TeamView& view) override {
    if (view.tick == 30) {
#if defined(PLUGIN_SEGFAULT)
      *static_cast<volatile int*>(nullptr) = 1;
#elif defined(PLUGIN_THROW)
      throw std::runtime_error("tick 30 is one too many");
#elif defined(PLUGIN_LOOP)
      [[maybe_unused]] volatile int spin = 0;
      for (;;) spin = 1;
#endif
    }
    pitchlab::TeamCommand c;
    for (auto& w : c.wheels) w = {speed_, speed_};
#if defined(PLUGIN_NAN)
    if (view.tick == 30) c.wheels[2].right = std::nan("");
#endif
    return c;
  }

 private:
  double speed_;
};

}  // namespace

PITCHLAB_EXPORT_TEAM(FailingTeam, "a plugin that fails at tick 30 (tests)", Params())
