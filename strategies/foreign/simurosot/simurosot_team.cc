#include "strategies/foreign/simurosot/simurosot_team.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "strategies/core/registry.h"
#include "strategies/foreign/library_strategy.h"

namespace pitchlab {

namespace {
constexpr const char* kName = "simurosot";

void DeriveSimuroSot(StrategyDef& def) {
  simurosot::ParseSideRule(def.values.GetString("side"), kName);
  simurosot::ParseTeamColour(def.values.GetString("colour"), kName);
  simurosot::DeriveLibraryFile(def, kName);
}

std::unique_ptr<Strategy> MakeSimuroSot(
    const ParamValues& values, std::shared_ptr<const simurosot::LibraryDescription> d) {
  return std::make_unique<SimuroSotTeam>(values, std::move(d));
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
          .Include(simurosot::LibraryFileParams())
          .String("side", "colour",
                  "goal the library defends in SimuroSot's absolute frame: colour (the "
                  "simulator's: right for blue, left for yellow), left, right, home "
                  "(left in the first half, right in the second) or away")
          .String("colour", "blue",
                  "our colour: whosBall codes (blue = 1, yellow = 2) and, with "
                  "side=colour, our goal; blue or yellow")
          .Include(simurosot::IsolationParams());
  return table;
}

SimuroSotTeam::SimuroSotTeam(const ParamValues& values,
                             std::shared_ptr<const simurosot::LibraryDescription> d)
    : Strategy(values),
      description_(d != nullptr
                       ? std::move(d)
                       : std::make_shared<const simurosot::LibraryDescription>()),
      options_(simurosot::ReadLibraryOptions(values, kName)),
      in_process_(simurosot::ReadInProcess(values, kName)),
      side_(simurosot::ParseSideRule(values.GetString("side"), kName)),
      colour_(simurosot::ParseTeamColour(values.GetString("colour"), kName)) {}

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
  library_ = simurosot::StartLibrary(options_, in_process_, *description_, params());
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
    library_->Call(simurosot::host::kStrategy);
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
  TeamCommand command = simurosot::CommandFromEnvironment(env, view.max_wheel_speed);
  command.mode = library_->block().command.mode;  // the library's labels, if any
  command.roles = library_->block().command.roles;
  return command;
}

[[maybe_unused]] static const bool kRegistered = RegisterStrategy(StrategyInfo{
    kName,
    "a team played by a FIRA SimuroSot strategy library (lib=path/to/team.so; "
    "Create/Strategy/Destroy, inches and degrees), in a process of its own by default",
    &SimuroSotParams(),
    [](const ParamValues& values) { return MakeSimuroSot(values, nullptr); },
    DeriveSimuroSot,
    [](const StrategyInfo& base, const Spec& spec, const std::string& base_dir) {
      return simurosot::SpecialiseForLibrary(
          base, spec, base_dir, simurosot::LibraryKind::kSimuroSot, MakeSimuroSot);
    }});

}  // namespace pitchlab
