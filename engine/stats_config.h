// How the per-team statistics (engine/match_stats.h) are measured: the distances (m)
// and, for the three statistics the paper does not pin down exactly, which definition
// is used. Each definition is a value (an enum and its name), chosen per match as the
// match conditions stats.possession, stats.passes and stats.stalemates
// (engine/match_config_fields.h: `pitchlab conditions`, `--match KEY=VALUE`, a config's
// [match] table); the definitions themselves are spelt out in match_stats.h, and the
// chosen ones are recorded with the match config (summary JSON, manifests, replays) and
// in the metric table's definition text (experiments/metrics/team_metrics.h).
//
// Defaults: the definitions closest to the paper's text (Guarnizo et al. 2015, as
// strategies/principle/README.md quotes it):
//  - possession kControl: "the minimal distance between the robot and the ball, where it
//    is possible for the robot to shoot the ball". control_distance 0.10 m is that
//    distance for this robot and ball: contact is at half a robot plus the ball radius,
//    0.0375 + 0.02135 = 0.059 m face on and 0.053 + 0.021 = 0.074 m at a corner; 0.10 m
//    leaves a gap of 4 cm (face) to 2.6 cm (corner), what a robot at its top speed
//    (2.9 m/s, 4.8 cm per 60 Hz tick) closes within a tick before pushing the ball, so
//    a robot that near can shoot it now. The principle strategy's own possession
//    distance is 0.09 m (strategies/principle/principle_params.cc: 0.12-0.2 played
//    alike); 0.10 m is within that plateau and one definition for both teams.
//  - passes kControl: the paper does not define a successful pass; a pass is the ball
//    going from one player to a teammate who then has it, so the receiver must control
//    the ball (as possession), not merely touch it: the default team's two chasers
//    bumping the same ball in turn are not passing.
//  - stalemates kPinning: the opponent's many "fouls and stalemates" came from "two or
//    more opposing players go[ing] for the ball at the same time and block[ing] the
//    ball, without coordination": a stalemate is charged to the team(s) whose robots
//    block the ball when it is called.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pitchlab {

// Ball possession (match_stats.h, possession). Names: "control", "last_touch",
// "nearest_team".
enum class PossessionDefinition : std::uint8_t {
  kControl,      // nearest robot within control_distance and nearer than any opponent
  kLastTouch,    // the team that touched the ball last
  kNearestTeam,  // the team with the robot nearest the ball, at any distance
};

// Successful passes (match_stats.h, passes). Names: "control", "touch".
enum class PassDefinition : std::uint8_t {
  kControl,  // a teammate controls the ball after it travelled min_pass_distance
  kTouch,    // the next robot to touch the ball is a teammate, after min_pass_distance
};

// Whom a stalemate is charged to (match_stats.h, stalemates). Names: "pinning", "half",
// "nobody".
enum class StalemateAttribution : std::uint8_t {
  kPinning,  // the team(s) with a robot within pin_distance of the ball at the call
  kHalf,     // the team in whose half (goal area) the ball is at the call
  kNobody,   // nobody: "fouls and stalemates" is then fouls alone
};

struct StatsConfig {
  double control_distance = 0.10;       // ball centre to robot centre (m)
  double min_pass_distance = 0.30;      // ball travel for a pass (m)
  double shot_confirm_distance = 0.10;  // (m) untouched travel that confirms a shot
  // A robot "pins" the ball at a stalemate call when its centre is within this of the
  // ball's (m): the control distance, as a robot that near blocks the ball's way out
  // (contact is at 0.059-0.074 m).
  double pin_distance = 0.10;
  PossessionDefinition possession = PossessionDefinition::kControl;
  PassDefinition passes = PassDefinition::kControl;
  StalemateAttribution stalemates = StalemateAttribution::kPinning;

  friend bool operator==(const StatsConfig&, const StatsConfig&) = default;
};

// The definitions in force before they were choices (possession kControl, passes
// kTouch, stalemates kHalf; the distances as now): what a match config recorded
// without a "stats" group (a replay, game stream or manifest written before it)
// measured its statistics by, so that such a game is verified against its own rules.
StatsConfig LegacyStatsConfig();

// The names of each rule, indexed by the enum's value (the first is the default).
const std::vector<std::string>& PossessionDefinitionNames();
const std::vector<std::string>& PassDefinitionNames();
const std::vector<std::string>& StalemateAttributionNames();
std::string PossessionDefinitionName(PossessionDefinition rule);
std::string PassDefinitionName(PassDefinition rule);
std::string StalemateAttributionName(StalemateAttribution rule);

// One sentence per rule, for reports (the metric table's definition text).
std::string PossessionDefinitionText(const StatsConfig& config);
std::string PassDefinitionText(const StatsConfig& config);
std::string StalemateAttributionText(const StatsConfig& config);

// The rule named `name`; throws std::invalid_argument naming the field
// ("stats.possession"), the value and the allowed names (with a "did you mean").
PossessionDefinition ParsePossessionDefinition(std::string_view name);
PassDefinition ParsePassDefinition(std::string_view name);
StalemateAttribution ParseStalemateAttribution(std::string_view name);

}  // namespace pitchlab
