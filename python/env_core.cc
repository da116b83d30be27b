#include "python/env_core.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "base/rng.h"

namespace pitchlab::python {
namespace {

float* WriteBody(const BodyState& b, float* out) {
  *out++ = static_cast<float>(b.pos.x);
  *out++ = static_cast<float>(b.pos.y);
  *out++ = static_cast<float>(b.heading);
  *out++ = static_cast<float>(b.vel.x);
  *out++ = static_cast<float>(b.vel.y);
  *out++ = static_cast<float>(b.angular_vel);
  return out;
}

}  // namespace

void WriteObservation(const TeamView& v, float* out) {
  *out++ = static_cast<float>(v.ball.pos.x);
  *out++ = static_cast<float>(v.ball.pos.y);
  *out++ = static_cast<float>(v.ball.vel.x);
  *out++ = static_cast<float>(v.ball.vel.y);
  for (const BodyState& b : v.us) out = WriteBody(b, out);
  for (const BodyState& b : v.them) out = WriteBody(b, out);
  *out++ = static_cast<float>(v.time);
  *out++ = static_cast<float>(v.half);
  *out++ = static_cast<float>(static_cast<int>(v.game_state));
  *out++ = static_cast<float>(static_cast<int>(v.restart_owner));
  *out++ = static_cast<float>(v.our_score);
  *out++ = static_cast<float>(v.their_score);
}

std::uint64_t EpisodeSeed(std::uint64_t base, std::int64_t episode) {
  return episode == 0 ? base : SeedFor(base, static_cast<std::uint64_t>(episode));
}

ControlledGame::ControlledGame(std::shared_ptr<const GameSetup> setup)
    : setup_(std::move(setup)) {}

ControlledGame::~ControlledGame() {
  match_.reset();  // before the teams it points at
}

void ControlledGame::Reset(std::uint64_t seed) {
  match_.reset();
  opponent_ = setup_->opponent->Make();
  seed_ = seed;
  Team& home = setup_->side == kHome ? static_cast<Team&>(driven_) : *opponent_;
  Team& away = setup_->side == kHome ? *opponent_ : static_cast<Team&>(driven_);
  driven_.SetCommand({});
  match_ = std::make_unique<Match>(setup_->match, home, away, seed);
}

std::string NonFiniteAction(const double* action) {
  for (int i = 0; i < kActionSize; ++i) {
    if (std::isfinite(action[i])) continue;
    return fmt::format(
        "the action is not a finite number: action[{}] (robot {}, {} wheel) = {}; a NaN "
        "or an infinity is no command (the driven team forfeits, as a C++ team does)",
        i, i / 2, i % 2 == 0 ? "left" : "right", action[i]);
  }
  return "";
}

StepOutcome ControlledGame::Step(const double* action) {
  StepOutcome out;
  if (!match_ || match_->Finished()) {
    out.terminated = true;
    return out;
  }
  const double scale = setup_->normalised ? setup_->match.robot.max_wheel_speed : 1.0;
  TeamCommand cmd;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    double l = action[2 * r], rr = action[2 * r + 1];
    if (setup_->normalised) {  // clipped to [-1, 1]; a NaN is caught below
      l = std::isnan(l) ? l : std::clamp(l, -1.0, 1.0);
      rr = std::isnan(rr) ? rr : std::clamp(rr, -1.0, 1.0);
    }
    cmd.wheels[r] = {l * scale, rr * scale};
  }
  driven_.SetCommand(cmd);
  if (std::string why = NonFiniteAction(action); !why.empty()) {
    driven_.SetFailure(std::move(why));
  }
  const auto before = match_->world().score;
  match_->Step();
  const auto after = match_->world().score;
  const int us = setup_->side, them = Opponent(us);
  out.goals_for = after[us] - before[us];
  out.goals_against = after[them] - before[them];
  out.terminated = match_->Finished();
  out.call = match_->last_call();
  return out;
}

GameBatch::GameBatch(std::shared_ptr<const GameSetup> setup, int n)
    : base_seeds_(n, 0), episodes_(n, 0) {
  for (int i = 0; i < n; ++i) games_.push_back(std::make_unique<ControlledGame>(setup));
}

void GameBatch::Reset(const std::vector<std::uint64_t>& seeds, float* obs) {
  tbb::parallel_for(0, size(), [&](int i) {
    base_seeds_[i] = seeds[i];
    episodes_[i] = 0;
    games_[i]->Reset(seeds[i]);
    WriteObservation(games_[i]->View(), obs + static_cast<std::ptrdiff_t>(i) * kObsSize);
  });
}

void GameBatch::Step(const double* actions, float* obs, float* final_obs,
                     std::vector<StepOutcome>& outcomes,
                     std::vector<std::optional<MatchResult>>& results) {
  outcomes.assign(games_.size(), StepOutcome{});
  results.assign(games_.size(), std::nullopt);
  tbb::parallel_for(0, size(), [&](int i) {
    ControlledGame& g = *games_[i];
    const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(i);
    outcomes[i] = g.Step(actions + at * kActionSize);
    WriteObservation(g.View(), final_obs + at * kObsSize);
    if (outcomes[i].terminated) {
      results[i] = g.Result();
      ++episodes_[i];
      g.Reset(EpisodeSeed(base_seeds_[i], episodes_[i]));
      WriteObservation(g.View(), obs + at * kObsSize);
    } else {
      std::copy_n(final_obs + at * kObsSize, kObsSize, obs + at * kObsSize);
    }
  });
}

}  // namespace pitchlab::python
