#include "engine/match.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "base/seed_streams.h"
#include "engine/match_config_json.h"
#include "engine/physics_world.h"
#include "engine/referee/restart_placement.h"

namespace pitchlab {
namespace {

GameState GameStateFor(RestartKind k) {
  switch (k) {
    case RestartKind::kKickOff:
      return GameState::kPlaceKick;
    case RestartKind::kPenaltyKick:
      return GameState::kPenaltyKick;
    case RestartKind::kGoalKick:
      return GameState::kGoalKick;
    case RestartKind::kFreeBall:
      return GameState::kFreeBall;
    case RestartKind::kNone:
      break;
  }
  return GameState::kPlay;
}

WheelCommand Sanitize(WheelCommand w, double limit) {
  auto clamp = [limit](double v) {
    if (!std::isfinite(v)) return 0.0;
    return v > limit ? limit : (v < -limit ? -limit : v);
  };
  return {clamp(w.left), clamp(w.right)};
}

BodyState Turned(const BodyState& b, bool turn) {
  if (!turn) return b;
  return {-b.pos, WrapAngle(b.heading + kPi), -b.vel, b.angular_vel};
}

void FoldState(StateHash& h, const WorldState& w) {
  h.Add(static_cast<std::uint64_t>(w.tick));
  h.Add(static_cast<int>(w.game_state));
  h.Add(w.score[0]);
  h.Add(w.score[1]);
  h.Add(w.ball.pos.x);
  h.Add(w.ball.pos.y);
  h.Add(w.ball.vel.x);
  h.Add(w.ball.vel.y);
  for (const auto& team : w.robots) {
    for (const BodyState& b : team) {
      h.Add(b.pos.x);
      h.Add(b.pos.y);
      h.Add(b.heading);
      h.Add(b.vel.x);
      h.Add(b.vel.y);
      h.Add(b.angular_vel);
    }
  }
}

}  // namespace

Match::Match(const MatchConfig& config, Team& home, Team& away, std::uint64_t seed)
    : config_((ValidateMatchConfig(config), config)),
      teams_{&home, &away},
      seed_(seed),
      camera_rng_(SeedFor(seed, kCameraNoiseStream)),
      placement_rng_(SeedFor(seed, kRestartPlacementStream)),
      physics_(std::make_unique<PhysicsWorld>(config_)),
      referee_(config_),
      stats_(config_.stats, {home.Labels(), away.Labels()},
             config_.ball.rolling_deceleration),
      ticks_per_half_(config_.TicksPerHalf()) {
  try {
    home.Reset(SeedFor(seed, kHomeTeamStream));
  } catch (const TeamFailure& e) {
    Forfeited(kHome, e);
  }
  if (!finished_) {
    try {
      away.Reset(SeedFor(seed, kAwayTeamStream));
    } catch (const TeamFailure& e) {
      Forfeited(kAway, e);
    }
  }
  Call kickoff;
  kickoff.restart = RestartKind::kKickOff;
  kickoff.restart_team = kHome;
  ApplyCall(kickoff);

  ReplayHeader& h = replay_.header;
  h.home_name = home.Name();
  h.away_name = away.Name();
  h.labels = {home.Labels(), away.Labels()};
  h.field_name = config_.field.name;
  h.field_length = config_.field.length;
  h.field_width = config_.field.width;
  h.decision_hz = config_.decision_hz;
  h.half_duration = config_.half_duration;
  h.seed = seed;
  h.config_json = MatchConfigJson(config_);
  if (config_.camera.latency_ticks > 0) history_.push_back(world_);
}

Match::~Match() = default;

void Match::Forfeited(int team, const TeamFailure& failure) {
  forfeit_ = Forfeit{team, world_.tick, failure.what()};
  finished_ = true;
}

TeamView Match::MakeView(const MatchConfig& config, const WorldState& world, int team) {
  const bool turn = AttackSign(team, world.half) < 0;
  TeamView v;
  v.tick = world.tick;
  v.time = world.time;
  v.half_duration = config.half_duration;
  v.half = world.half;
  v.dt = config.Dt();
  v.game_state = world.game_state;
  v.restart_owner = world.restart_team < 0       ? RestartOwner::kAnyone
                    : world.restart_team == team ? RestartOwner::kUs
                                                 : RestartOwner::kThem;
  v.our_score = world.score[team];
  v.their_score = world.score[Opponent(team)];
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    v.us[r] = Turned(world.robots[team][r], turn);
    v.them[r] = Turned(world.robots[Opponent(team)][r], turn);
  }
  v.ball.pos = turn ? -world.ball.pos : world.ball.pos;
  v.ball.vel = turn ? -world.ball.vel : world.ball.vel;
  v.field = &config.field;
  v.robot_size = config.robot.size;
  v.ball_radius = config.ball.radius;
  v.max_wheel_speed = config.robot.max_wheel_speed;
  v.wheel_track = config.robot.wheel_track;
  return v;
}

TeamView Match::CameraView(int team) {
  const CameraConfig& cam = config_.camera;
  if (cam.latency_ticks == 0 && cam.position_noise == 0.0 && cam.heading_noise == 0.0) {
    return MakeView(config_, world_, team);
  }
  // The referee's information (state, score, clock) is current; poses are delayed.
  WorldState seen = history_.empty() ? world_ : history_.front();
  seen.tick = world_.tick;
  seen.time = world_.time;
  seen.game_state = world_.game_state;
  seen.restart_team = world_.restart_team;
  seen.score = world_.score;
  seen.half = world_.half;
  if (cam.position_noise > 0.0 || cam.heading_noise > 0.0) {
    auto jitter = [&](Vec2& p) {
      p.x += cam.position_noise * camera_rng_.Gaussian();
      p.y += cam.position_noise * camera_rng_.Gaussian();
    };
    for (auto& robots : seen.robots) {
      for (BodyState& b : robots) {
        jitter(b.pos);
        b.heading = WrapAngle(b.heading + cam.heading_noise * camera_rng_.Gaussian());
      }
    }
    jitter(seen.ball.pos);
  }
  return MakeView(config_, seen, team);
}

void Match::ApplyCall(const Call& call) {
  if (call.kind == CallKind::kGoal) ++world_.score[call.team];
  if (call.restart == RestartKind::kNone) return;
  PlaceForRestart(call, config_, world_);
  if (config_.placement_jitter > 0.0 || config_.placement_heading_jitter > 0.0) {
    for (auto& robots : world_.robots) {
      for (BodyState& b : robots) {
        b.pos.x += config_.placement_jitter * placement_rng_.Uniform(-1.0, 1.0);
        b.pos.y += config_.placement_jitter * placement_rng_.Uniform(-1.0, 1.0);
        b.heading = WrapAngle(b.heading + config_.placement_heading_jitter *
                                              placement_rng_.Uniform(-1.0, 1.0));
      }
    }
  }
  physics_->SetState(world_);
  world_.game_state = GameStateFor(call.restart);
  world_.restart_team = call.restart_team;
  restart_until_ = world_.time + config_.referee.restart_state_time;
  referee_.Reset();
}

const TeamView& Match::NextView(int team) {
  if (!next_views_) {
    // Home first, as Step asks them: the camera noise is drawn in the same order.
    TeamView home = CameraView(kHome);
    next_views_.emplace(std::array<TeamView, kTeams>{home, CameraView(kAway)});
  }
  return (*next_views_)[team];
}

bool Match::Step() {
  if (finished_) return false;
  last_call_.reset();
  std::array<TeamCommand, kTeams> cmds;
  std::array<std::array<WheelCommand, kRobotsPerTeam>, kTeams> wheels;
  for (int t = 0; t < kTeams; ++t) {
    try {
      cmds[t] = teams_[t]->Decide(next_views_ ? (*next_views_)[t] : CameraView(t));
    } catch (const TeamFailure& e) {
      next_views_.reset();
      Forfeited(t, e);
      return false;
    }
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      wheels[t][r] = Sanitize(cmds[t].wheels[r], config_.robot.max_wheel_speed);
    }
  }
  next_views_.reset();
  StepContacts contacts;
  last_substeps_ = physics_->Step(wheels, contacts);
  const Vec2 ball_prev = world_.ball.pos;
  physics_->ReadState(world_);
  ++world_.tick;
  world_.time = static_cast<double>(world_.tick) * config_.Dt();

  if (world_.game_state != GameState::kPlay &&
      ((contacts.ball_touch[0] | contacts.ball_touch[1]) != 0 ||
       world_.time >= restart_until_)) {
    world_.game_state = GameState::kPlay;
    world_.restart_team = -1;
  }

  TickFacts facts;
  facts.world = &world_;
  facts.field = &config_.field;
  facts.robot_size = config_.robot.size;
  facts.ball_radius = config_.ball.radius;
  facts.dt = config_.Dt();
  facts.ball_prev = ball_prev;
  facts.ball_touch = contacts.ball_touch;
  facts.goalkeeper_contacts = contacts.goalkeeper_contacts;
  facts.areas = CountAllAreas(facts);

  std::optional<Call> call = referee_.Observe(facts);
  stats_.Observe(facts, call, cmds);
  const bool half_end = world_.tick == ticks_per_half_;
  const bool full_end = world_.tick >= 2 * ticks_per_half_;
  // The clock's call when the half or the match ends on a tick without a referee's
  // call; half time is followed by away's kick-off (below).
  Call time_call;
  time_call.kind = full_end ? CallKind::kFullTime : CallKind::kHalfTime;
  time_call.rule = full_end ? CallRule::kFullTime : CallRule::kHalfTime;
  if (!full_end) {
    time_call.restart = RestartKind::kKickOff;
    time_call.restart_team = kAway;
  }
  // A referee's call on the tick the half (or the match) ends: the clock's call follows
  // it and the clock's restart is the one that happens, so that is what is recorded
  // and shown (TickRecord::clock_call); the call's own restart is still applied first,
  // as it always was, and the clock's then replaces it.
  const bool clock_too = call && (half_end || full_end);
  std::optional<Call> shown = call;
  if (clock_too) {
    shown->restart = time_call.restart;
    shown->restart_team = time_call.restart_team;
  }
  if (record_replay_) {
    const Call* recorded =
        shown ? &*shown : ((half_end || full_end) ? &time_call : nullptr);
    replay_.ticks.push_back(MakeTickRecord(world_, cmds, recorded));
    replay_.ticks.back().clock_call = clock_too;
  }
  if (shown) {
    last_call_ = shown;
  } else if (half_end || full_end) {
    last_call_ = time_call;
  }
  if (call) ApplyCall(*call);
  if (full_end) {
    finished_ = true;
  } else if (half_end) {
    world_.half = 1;
    Call kickoff;
    kickoff.kind = CallKind::kHalfTime;
    kickoff.restart = RestartKind::kKickOff;
    kickoff.restart_team = kAway;
    ApplyCall(kickoff);
  }
  FoldState(hash_, world_);
  if (config_.camera.latency_ticks > 0) {
    history_.push_back(world_);
    // Keep latency + 1 states: the oldest is what the camera shows next tick.
    while (static_cast<int>(history_.size()) > config_.camera.latency_ticks + 1) {
      history_.pop_front();
    }
  }
  return !finished_;
}

MatchResult Match::Run() {
  while (Step()) {
  }
  return Result();
}

MatchResult Match::Result() const {
  MatchResult r;
  r.score = world_.score;
  r.stats = stats_.Result();
  r.hash = hash_.value();
  r.ticks = world_.tick;
  r.forfeit = forfeit_;
  return r;
}

Replay Match::TakeReplay() {
  replay_.match_hash = hash_.value();
  Replay out = std::move(replay_);
  replay_ = Replay{};
  replay_.header = out.header;
  return out;
}

void Match::SetWorldState(const WorldState& state) {
  next_views_.reset();
  world_ = state;
  physics_->SetState(world_);
}

void Match::StartFrom(const WorldState& state, std::optional<int> kickoff_team) {
  if (kickoff_team && *kickoff_team != kHome && *kickoff_team != kAway) {
    throw std::invalid_argument(
        "Match::StartFrom: kickoff_team must be 0 (home) or 1 "
        "(away), got " +
        std::to_string(*kickoff_team));
  }
  next_views_.reset();
  last_call_.reset();
  world_ = state;
  if (kickoff_team) {
    Call kickoff;
    kickoff.restart = RestartKind::kKickOff;
    kickoff.restart_team = *kickoff_team;
    ApplyCall(kickoff);  // places, sets the game state, resets the referee
  } else {
    world_.game_state = GameState::kPlay;
    world_.restart_team = -1;
    restart_until_ = world_.time;
    physics_->SetState(world_);
  }
  // Nothing from before counts: no pending foul run, last touch or violation.
  referee_.Reset();
  stats_ = StatsRecorder(config_.stats, replay_.header.labels,
                         config_.ball.rolling_deceleration);
  hash_ = StateHash{};
  history_.clear();
  if (config_.camera.latency_ticks > 0) history_.push_back(world_);
  replay_.ticks.clear();
}

}  // namespace pitchlab
