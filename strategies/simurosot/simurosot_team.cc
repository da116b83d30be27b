#include "strategies/simurosot/simurosot_team.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "strategies/registry.h"
#include "strategies/simurosot/library_file.h"

namespace pitchlab {

namespace {
constexpr const char* kName = "simurosot";

bool ParseIsolate(const std::string& text) {  // true: in-process
  if (text == "process") return false;
  if (text == "none") return true;
  throw std::invalid_argument(std::string(kName) + ": isolate '" + text +
                              "' is not allowed; allowed: process, none");
}

// Checks what can be checked before any game and fills in `lib_hash`: a spec that pins
// a hash (a resolved spec read back, or a user's) must match the file as it is now.
void DeriveSimuroSot(StrategyDef& def) {
  const std::string path = simurosot::LibraryPath(def.values.GetString("lib"), kName);
  simurosot::ParseSideRule(def.values.GetString("side"), kName);
  simurosot::ParseTeamColour(def.values.GetString("colour"), kName);
  if (!ParseIsolate(def.values.GetString("isolate"))) simurosot::TeamHostPath();
  const std::string hash = simurosot::LibraryContentHash(path);
  const bool pinned = std::find(def.explicit_params.begin(), def.explicit_params.end(),
                                "lib_hash") != def.explicit_params.end();
  if (pinned && def.values.GetString("lib_hash") != hash) {
    throw std::invalid_argument(std::string(kName) + ": the library '" + path +
                                "' has changed: its content hash is " + hash +
                                ", the spec expects " + def.values.GetString("lib_hash"));
  }
  def.values.Set("lib_hash", hash);
}

// "home[2].velocityLeft = nan" for the first wheel command that is no finite number.
std::string NonFiniteWheel(const Environment& env) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    for (const bool left : {true, false}) {
      const double v = left ? env.home[i].velocityLeft : env.home[i].velocityRight;
      if (std::isfinite(v)) continue;
      char buf[96];
      std::snprintf(buf, sizeof buf, "home[%d].%s = %g", i,
                    left ? "velocityLeft" : "velocityRight", v);
      return buf;
    }
  }
  return "";
}

}  // namespace

const ParamTable& SimuroSotParams() {
  static const ParamTable table =
      ParamTable()
          .String("lib", "",
                  "path of the SimuroSot strategy library (.so exporting Create, "
                  "Strategy, Destroy); required")
          .String("lib_hash", "",
                  "content hash of lib (fnv1a64:16 hex digits), filled in when the spec "
                  "is resolved; give it to insist on that exact file")
          .String("side", "colour",
                  "goal the library defends in SimuroSot's absolute frame: colour (the "
                  "simulator's: right for blue, left for yellow), left, right, home "
                  "(left in the first half, right in the second) or away")
          .String("colour", "blue",
                  "our colour: whosBall codes (blue = 1, yellow = 2) and, with "
                  "side=colour, our goal; blue or yellow")
          .String("isolate", "process",
                  "process: the library runs in a helper process of its own (crashes, "
                  "hangs and exits forfeit the game); none: in pitchlab's process "
                  "(faster; a crash ends the run)")
          .Double("call_timeout", 1.0, 0.001, 3600.0, "s",
                  "time limit per Strategy/Destroy call with isolate=process (loading "
                  "and Create: 10 times as long); over it, the game is forfeited")
          .Fixed()
          .Int("memory_limit", 1024, 0, 1 << 20, "MB",
               "address-space limit of the library's process with isolate=process (0: "
               "none)")
          .Fixed();
  return table;
}

SimuroSotTeam::SimuroSotTeam(const ParamValues& values)
    : Strategy(values),
      in_process_(ParseIsolate(values.GetString("isolate"))),
      side_(simurosot::ParseSideRule(values.GetString("side"), kName)),
      colour_(simurosot::ParseTeamColour(values.GetString("colour"), kName)) {
  options_.path = simurosot::LibraryPath(values.GetString("lib"), kName);
  options_.call_timeout = values.GetDouble("call_timeout");
  options_.memory_limit_mb = values.GetInt("memory_limit");
}

SimuroSotTeam::~SimuroSotTeam() { DestroyIfCreated(); }

void SimuroSotTeam::DestroyIfCreated() {
  if (created_) library_->Destroy();
  created_ = false;
  library_.reset();
}

void SimuroSotTeam::Reset(std::uint64_t /*seed*/) {
  DestroyIfCreated();
  has_last_ball_ = false;
  calls_ = 0;
  library_ = in_process_ ? simurosot::LoadInProcess(options_)
                         : simurosot::StartInChild(options_);
  try {
    library_->Create();
  } catch (const TeamFailure&) {
    library_.reset();
    throw;
  }
  created_ = true;
}

TeamCommand SimuroSotTeam::Decide(const TeamView& view) {
  if (!created_) Reset(0);
  const simurosot::FieldSide side = simurosot::SideInHalf(side_, view.half, colour_);
  const simurosot::FieldExtent extent = simurosot::ExtentOf(view);
  const Vector3D ball = simurosot::ToInches(view.ball.pos, side, extent);
  // The view turns at half time (and the side may change with it), so the previous
  // ball of the other half is in another frame: start afresh.
  if (!has_last_ball_ || view.half != last_half_) last_ball_ = ball;
  Environment& env = library_->env();
  simurosot::FillEnvironment(view, side, colour_, last_ball_, &env);
  try {
    library_->Strategy();
  } catch (const TeamFailure&) {
    created_ = false;  // the instance is dead: no Destroy
    library_.reset();
    throw;
  }
  ++calls_;
  // Next tick's lastBall is this tick's ball, whatever the library wrote into env.
  last_ball_ = ball;
  has_last_ball_ = true;
  last_half_ = view.half;
  // A NaN or an infinity is no command: clamping it to some speed would make up a
  // decision the library never made.
  if (const std::string bad = NonFiniteWheel(env); !bad.empty()) {
    throw TeamFailure("Strategy wrote a wheel command that is not a finite number (" +
                      bad + ", call " + std::to_string(calls_) + ")");
  }
  return simurosot::CommandFromEnvironment(env, view.max_wheel_speed);
}

[[maybe_unused]] static const bool kRegistered = RegisterStrategy(StrategyInfo{
    kName,
    "a team played by a FIRA SimuroSot strategy library (lib=path/to/team.so; "
    "Create/Strategy/Destroy, inches and degrees), in a process of its own by default",
    &SimuroSotParams(),
    [](const ParamValues& values) -> std::unique_ptr<Strategy> {
      return std::make_unique<SimuroSotTeam>(values);
    },
    DeriveSimuroSot});

}  // namespace pitchlab
