#include "engine/match_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "base/suggest.h"
#include "engine/label_name.h"

namespace pitchlab {
namespace {

constexpr std::uint8_t kRobotMask = (1u << kRobotsPerTeam) - 1u;

void RequireNonNegative(double value, const char* field, const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(
        std::string("StatsConfig.") + field + " = " + std::to_string(value) +
        " is invalid; allowed: a finite value >= 0 (" + unit + ")");
  }
}

bool IsTeam(int team) { return team == kHome || team == kAway; }

void RequireRule(int value, const char* field, const std::vector<std::string>& names) {
  if (value < 0 || value >= static_cast<int>(names.size())) {
    throw std::invalid_argument(std::string("StatsConfig.") + field + " = " +
                                std::to_string(value) +
                                " is not a rule; allowed: " + JoinNames(names));
  }
}

// Squared distance (m^2) from the ball to team t's nearest robot.
double NearestSquared(const WorldState& world, int t) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const BodyState& robot : world.robots[t]) {
    nearest = std::min(nearest, (robot.pos - world.ball.pos).SquaredNorm());
  }
  return nearest;
}

// True when some robot's centre is within `distance` of the ball's.
bool NearestWithin(const WorldState& world, double distance) {
  const double reach = distance * distance;
  return NearestSquared(world, kHome) <= reach || NearestSquared(world, kAway) <= reach;
}

// The team whose nearest robot is strictly nearer to the ball; -1 when equally near.
int NearestTeam(const WorldState& world) {
  const double home = NearestSquared(world, kHome);
  const double away = NearestSquared(world, kAway);
  return home < away ? kHome : away < home ? kAway : -1;
}

// Lowest robot index set in `mask`, skipping `skip` (-1 skips nothing); -1 if none.
int LowestRobot(std::uint8_t mask, int skip) {
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (r != skip && (mask & (1u << r)) != 0) return r;
  }
  return -1;
}

void ValidateCall(const Call& call) {
  const bool needs_team =
      call.kind == CallKind::kGoal || call.kind == CallKind::kDisallowedGoal ||
      call.kind == CallKind::kFoul || call.kind == CallKind::kGoalAreaStalemate;
  if (needs_team && !IsTeam(call.team)) {
    throw std::invalid_argument(std::string("StatsRecorder: a '") +
                                CallKindName(call.kind) +
                                "' call has Call::team = " + std::to_string(call.team) +
                                "; allowed: 0 (home) or 1 (away)");
  }
  if (static_cast<int>(call.foul) >= static_cast<int>(FoulKind::kCount)) {
    throw std::invalid_argument(
        "StatsRecorder: Call::foul = " + std::to_string(static_cast<int>(call.foul)) +
        " is not a FoulKind; allowed: 0.." +
        std::to_string(static_cast<int>(FoulKind::kCount) - 1));
  }
}

// Shares of ticks by label name: every declared name (at 0 when never reported), then
// whatever was reported, divided by `denominator`.
std::map<std::string, double> Shares(const std::vector<std::string>& names,
                                     const std::array<std::int64_t, 256>& counts,
                                     std::int64_t denominator) {
  std::map<std::string, std::int64_t> by_name;
  for (const std::string& name : names) by_name.emplace(name, 0);
  for (std::size_t index = 0; index < counts.size(); ++index) {
    if (counts[index] == 0) continue;
    by_name[LabelName(names, static_cast<std::uint8_t>(index))] += counts[index];
  }
  std::map<std::string, double> shares;
  for (const auto& [name, n] : by_name) {
    shares[name] =
        denominator > 0 ? static_cast<double>(n) / static_cast<double>(denominator) : 0.0;
  }
  return shares;
}

}  // namespace

int TeamStats::TotalFouls() const {
  return std::accumulate(fouls.begin(), fouls.end(), 0);
}

StatsRecorder::StatsRecorder(const StatsConfig& config,
                             std::array<LabelSet, kTeams> labels,
                             double rolling_deceleration)
    : config_(config),
      rolling_deceleration_(rolling_deceleration),
      labels_(std::move(labels)) {
  RequireNonNegative(config.control_distance, "control_distance", "m");
  RequireNonNegative(config.min_pass_distance, "min_pass_distance", "m");
  RequireNonNegative(config.shot_confirm_distance, "shot_confirm_distance", "m");
  RequireNonNegative(config.pin_distance, "pin_distance", "m");
  RequireNonNegative(rolling_deceleration, "rolling_deceleration (the ball's)", "m/s^2");
  RequireRule(static_cast<int>(config.possession), "possession",
              PossessionDefinitionNames());
  RequireRule(static_cast<int>(config.passes), "passes", PassDefinitionNames());
  RequireRule(static_cast<int>(config.stalemates), "stalemates",
              StalemateAttributionNames());
}

void StatsRecorder::Observe(const TickFacts& facts, const std::optional<Call>& call,
                            const std::array<TeamCommand, kTeams>& commands) {
  if (facts.world == nullptr || facts.field == nullptr) {
    throw std::invalid_argument(
        "StatsRecorder::Observe: TickFacts.world and TickFacts.field must not be null");
  }
  // Validate before changing anything, so a bad call leaves the recorder as it was.
  if (call) ValidateCall(*call);
  const WorldState& world = *facts.world;
  const std::array<std::uint8_t, kTeams> touch{
      static_cast<std::uint8_t>(facts.ball_touch[kHome] & kRobotMask),
      static_cast<std::uint8_t>(facts.ball_touch[kAway] & kRobotMask)};

  ++stats_.ticks;
  for (int t = 0; t < kTeams; ++t) {
    ++mode_ticks_[t][commands[t].mode];
    for (std::uint8_t role : commands[t].roles) ++role_ticks_[t][role];
  }
  const Controller control = FindController(world);
  ObservePossession(world, control, touch);
  ObserveShots(facts, touch);
  if (config_.passes == PassDefinition::kControl) {
    ObserveControlPasses(world, control);
  } else {
    ObserveTouchPasses(facts, touch);
  }
  prev_touch_ = touch;
  if (call) ObserveCall(world, *call);
}

StatsRecorder::Controller StatsRecorder::FindController(const WorldState& world) const {
  std::array<double, kTeams> nearest{};
  std::array<int, kTeams> robot{-1, -1};
  for (int t = 0; t < kTeams; ++t) {
    nearest[t] = std::numeric_limits<double>::infinity();
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const double d = (world.robots[t][r].pos - world.ball.pos).SquaredNorm();
      if (d < nearest[t]) {  // strictly: of equally near teammates the lowest index
        nearest[t] = d;
        robot[t] = r;
      }
    }
  }
  const double reach = config_.control_distance * config_.control_distance;
  Controller c;
  if (nearest[kHome] < nearest[kAway] && nearest[kHome] <= reach) {
    c = {kHome, robot[kHome]};
  } else if (nearest[kAway] < nearest[kHome] && nearest[kAway] <= reach) {
    c = {kAway, robot[kAway]};
  }
  return c;
}

void StatsRecorder::ObservePossession(const WorldState& world, const Controller& control,
                                      const std::array<std::uint8_t, kTeams>& touch) {
  switch (config_.possession) {
    case PossessionDefinition::kControl: {
      if (control.team >= 0) {
        controlling_team_ = control.team;
      } else if (NearestWithin(world, config_.control_distance)) {
        return;  // contested: equally near within the distance, the tick is nobody's
      }
      break;
    }
    case PossessionDefinition::kLastTouch:
      if (touch[kHome] != 0 && touch[kAway] != 0) return;  // both: nobody's tick
      if (touch[kHome] != 0) controlling_team_ = kHome;
      if (touch[kAway] != 0) controlling_team_ = kAway;
      break;
    case PossessionDefinition::kNearestTeam:
      controlling_team_ = NearestTeam(world);
      break;
  }
  if (controlling_team_ >= 0) ++control_ticks_[controlling_team_];
}

void StatsRecorder::ObserveControlPasses(const WorldState& world,
                                         const Controller& control) {
  if (control.team < 0) return;  // in flight or contested: the chain waits
  const Vec2 ball = world.ball.pos;
  if (control.team == last_touch_team_ && control.robot != last_touch_robot_ &&
      Distance(ball, last_touch_pos_) >= config_.min_pass_distance) {
    ++stats_.team[control.team].passes;
  }
  last_touch_team_ = control.team;
  last_touch_robot_ = control.robot;
  last_touch_pos_ = ball;
}

void StatsRecorder::ObserveShots(const TickFacts& facts,
                                 const std::array<std::uint8_t, kTeams>& touch) {
  const Vec2 ball_now = facts.world->ball.pos;
  const bool anyone_touches = (touch[kHome] | touch[kAway]) != 0;
  for (int t = 0; t < kTeams; ++t) {
    if (prev_touch_[t] != 0 && touch[t] == 0 && IsShot(facts, t)) {
      shot_pending_[t] = true;
      shot_release_[t] = ball_now;
    }
    if (!shot_pending_[t]) continue;
    if (anyone_touches || !IsShot(facts, t)) {
      shot_pending_[t] = false;
    } else if (Distance(ball_now, shot_release_[t]) >= config_.shot_confirm_distance) {
      ++stats_.team[t].shots;
      shot_pending_[t] = false;
    }
  }
}

void StatsRecorder::ObserveTouchPasses(const TickFacts& facts,
                                       const std::array<std::uint8_t, kTeams>& touch) {
  if (touch[kHome] != 0 && touch[kAway] != 0) {
    last_touch_team_ = -1;  // simultaneous touches: nobody's pass
    last_touch_robot_ = -1;
  } else if (touch[kHome] != 0 || touch[kAway] != 0) {
    const int t = touch[kHome] != 0 ? kHome : kAway;
    const Vec2 ball = facts.world->ball.pos;
    const bool same_team = last_touch_team_ == t;
    const int receiver = LowestRobot(touch[t], same_team ? last_touch_robot_ : -1);
    if (same_team && receiver >= 0 &&
        Distance(ball, last_touch_pos_) >= config_.min_pass_distance) {
      ++stats_.team[t].passes;
    }
    last_touch_team_ = t;
    if (receiver >= 0) last_touch_robot_ = receiver;
    last_touch_pos_ = ball;
  }
}

bool StatsRecorder::IsShot(const TickFacts& facts, int team) const {
  const WorldState& world = *facts.world;
  const double sign = AttackSign(team, world.half);
  const Vec2 p = world.ball.pos;
  const Vec2 v = world.ball.vel;
  const double towards = v.x * sign;  // speed component towards the goal line (m/s)
  if (!(towards > 0.0)) return false;
  const double to_line = sign * facts.field->HalfLength() - p.x;
  const double ahead = to_line * sign;  // distance along x to the line (m)
  if (ahead < 0.0) return false;        // already beyond it
  // The path is straight: it meets the line at a point fixed by the direction alone.
  const double y_at_line = p.y + v.y * (ahead / towards);
  if (!(std::abs(y_at_line) < facts.field->HalfGoalWidth())) return false;
  if (rolling_deceleration_ == 0.0) return true;  // never stops
  const double speed_sq = v.SquaredNorm();
  const double path = ahead * std::sqrt(speed_sq) / towards;  // along the path (m)
  return path <= speed_sq / (2.0 * rolling_deceleration_);
}

void StatsRecorder::ObserveCall(const WorldState& world, const Call& call) {
  // A shot that went in before it travelled the confirmation distance still counts.
  if (call.kind == CallKind::kGoal && !call.own_goal && shot_pending_[call.team]) {
    ++stats_.team[call.team].shots;
  }
  shot_pending_ = {false, false};
  switch (call.kind) {
    case CallKind::kGoal:
      ++stats_.team[call.team].goals;
      if (call.own_goal) ++stats_.team[Opponent(call.team)].own_goals;
      break;
    case CallKind::kDisallowedGoal:
      ++stats_.team[call.team].disallowed_goals;
      if (call.foul != FoulKind::kNone) {
        ++stats_.team[call.team].fouls[static_cast<int>(call.foul)];
      }
      break;
    case CallKind::kFoul:
      ++stats_.team[call.team].fouls[static_cast<int>(call.foul)];
      break;
    case CallKind::kGoalAreaStalemate:
    case CallKind::kFreeBall:
      ChargeStalemate(world, call);
      break;
    case CallKind::kNone:
    case CallKind::kHalfTime:
    case CallKind::kFullTime:
      break;
  }
  if (call.kind == CallKind::kNone) return;
  // A call stops play and the restart places the ball: control, the pass chain and any
  // touch in progress end here.
  controlling_team_ = -1;
  last_touch_team_ = -1;
  last_touch_robot_ = -1;
  prev_touch_ = {0, 0};
}

void StatsRecorder::ChargeStalemate(const WorldState& world, const Call& call) {
  switch (config_.stalemates) {
    case StalemateAttribution::kPinning: {
      // The world of the call's tick: the restart has not placed the ball yet.
      const double pin = config_.pin_distance * config_.pin_distance;
      for (int t = 0; t < kTeams; ++t) {
        for (const BodyState& robot : world.robots[t]) {
          if ((robot.pos - world.ball.pos).SquaredNorm() <= pin) {
            ++stats_.team[t].stalemates;
            break;
          }
        }
      }
      break;
    }
    case StalemateAttribution::kHalf:
      if (call.kind == CallKind::kGoalAreaStalemate) {
        ++stats_.team[call.team].stalemates;
      } else {
        for (int t = 0; t < kTeams; ++t) {
          if (call.spot.x * AttackSign(t, world.half) < 0.0) ++stats_.team[t].stalemates;
        }
      }
      break;
    case StalemateAttribution::kNobody:
      break;
  }
}

MatchStats StatsRecorder::Result() const {
  MatchStats result = stats_;
  const std::int64_t controlled = control_ticks_[kHome] + control_ticks_[kAway];
  for (int t = 0; t < kTeams; ++t) {
    TeamStats& s = result.team[t];
    s.possession = controlled > 0 ? static_cast<double>(control_ticks_[t]) /
                                        static_cast<double>(controlled)
                                  : 0.0;
    s.mode_share = Shares(labels_[t].modes, mode_ticks_[t], stats_.ticks);
    s.role_share =
        Shares(labels_[t].roles, role_ticks_[t], stats_.ticks * kRobotsPerTeam);
  }
  return result;
}

}  // namespace pitchlab
