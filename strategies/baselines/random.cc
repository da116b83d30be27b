// `random`: seeded random wheel commands. Every `interval` decisions each robot draws
// new wheel speeds, uniform in +-speed_scale x max_wheel_speed, from a pitchlab::Rng
// seeded in Reset(seed): the same seed gives the same commands. A noise floor for
// ratings, and a fuzzer for the engine.
#include "base/rng.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

const ParamTable& RandomParams() {
  static const ParamTable table =
      ParamTable()
          .Int("interval", 30, 1, 600, "ticks", "decisions between new random commands")
          .Double("speed_scale", 1.0, 0.0, 1.0, "",
                  "largest wheel speed drawn, as a fraction of max_wheel_speed");
  return table;
}

class Random : public Strategy {
 public:
  explicit Random(const ParamValues& values)
      : Strategy(values),
        interval_(values.GetInt("interval")),
        speed_scale_(values.GetDouble("speed_scale")) {}

  void Reset(std::uint64_t seed) override {
    rng_.Seed(seed);
    decisions_ = 0;
    draws_ = {};
  }

  TeamCommand Decide(const TeamView& view) override {
    if (decisions_ % interval_ == 0) {
      // Left then right wheel of robot 0, 1, ...: a fixed draw order.
      for (auto& d : draws_) d = rng_.Uniform(-1.0, 1.0);
    }
    ++decisions_;
    TeamCommand cmd;
    const double top = speed_scale_ * view.max_wheel_speed;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      cmd.wheels[i] = {draws_[2 * i] * top, draws_[2 * i + 1] * top};
    }
    return cmd;
  }

 private:
  std::int64_t interval_;
  double speed_scale_;
  Rng rng_{0};
  std::int64_t decisions_ = 0;
  std::array<double, 2 * kRobotsPerTeam> draws_{};
};

}  // namespace

PITCHLAB_REGISTER_STRATEGY(Random, "random",
                           "seeded random wheel commands, redrawn every `interval` "
                           "decisions",
                           RandomParams());

}  // namespace pitchlab
