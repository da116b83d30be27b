// Playing one job (experiments/run/play_game.h): an audited game is the same game with
// the teams' audits beside it, a tick limit ends the match there, a scripted start
// begins it from the given bodies; the batch runner hands the sink each game's audit,
// and its replay only when the job asks for it.
#include "experiments/run/play_game.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "experiments/run/batch_runner.h"
#include "experiments/run/stream/game_stream.h"

namespace pitchlab {
namespace {

Schedule Short(const std::vector<std::string>& specs, double half_duration = 3.0) {
  MatchConfig m;
  m.half_duration = half_duration;
  return Schedule(MakeEntrants(specs), RoundRobin(static_cast<int>(specs.size())), 2, 21,
                  std::make_shared<const MatchConfig>(m));
}

TEST(PlayGame, AnAuditedGameIsTheSameGameWithTheTeamsAudits) {
  const Schedule s = Short({"principle", "chaser"});
  for (std::int64_t i = 0; i < s.size(); ++i) {
    Job job = s.At(i);
    const PlayedGame plain = PlayGame(job);
    job.audit = true;
    const PlayedGame audited = PlayGame(job);
    EXPECT_EQ(GameJson(job, audited.result).dump(), GameJson(job, plain.result).dump())
        << i;
    EXPECT_FALSE(plain.audit.has_value());
    ASSERT_TRUE(audited.audit.has_value());
    for (const TeamAudit& a : *audited.audit) {
      EXPECT_EQ(a.ticks, audited.result.ticks) << i;  // one decision a tick
      EXPECT_EQ(a.violations, 0) << a.first_violation;
      EXPECT_GT(a.moving_robot_ticks, 0);
      double moved = 0.0;
      for (const double d : a.distance) moved += d;
      EXPECT_GT(moved, 0.1);
    }
  }
}

TEST(PlayGame, ATickLimitEndsTheMatchThere) {
  Job job = Short({"chaser", "wall"}).At(0);
  job.tick_limit = 25;
  const PlayedGame g = PlayGame(job, true);
  EXPECT_EQ(g.result.ticks, 25);
  EXPECT_EQ(g.replay->ticks.size(), 25u);
  EXPECT_EQ(g.replay->match_hash, g.result.hash);
}

TEST(PlayGame, AScriptedStartBeginsFromTheGivenBodies) {
  Job job = Short({"idle", "idle"}).At(0);
  auto start = std::make_shared<ScriptedStart>();
  start->ball = BallState{{0.3, -0.2}, {0.0, 0.0}};
  std::array<BodyState, kRobotsPerTeam> home{};
  for (int r = 0; r < kRobotsPerTeam; ++r) home[r].pos = {-0.2 - 0.1 * r, 0.5};
  start->robots[kHome] = home;
  job.start = start;
  job.tick_limit = 3;
  const PlayedGame g = PlayGame(job, true);
  ASSERT_EQ(g.replay->ticks.size(), 3u);
  const TickRecord& first = g.replay->ticks.front();
  EXPECT_EQ(first.game_state, GameState::kPlay);  // in play: no kick-off placement
  EXPECT_NEAR(first.ball.x, 0.3, 1e-3);           // idle teams: the ball lies still
  EXPECT_NEAR(first.robot_pos[kHome][4].x, -0.6, 1e-3);
  // The same job, the same game.
  EXPECT_EQ(PlayGame(job).result.hash, g.result.hash);
}

TEST(RunBatch, TheSinkGetsAuditsAndOnlyTheReplaysAskedFor) {
  const Schedule s = Short({"chaser", "wall", "idle"});
  std::vector<bool> replayed, audited;
  RunBatch(
      s.size(),
      [&](std::int64_t i) {
        Job job = s.At(i);
        job.audit = i % 2 == 0;
        job.return_replay = i % 3 == 0;
        return job;
      },
      BatchOptions{2, {}, ""},
      [&](const Job& job, const PlayedGame& game) {
        replayed.push_back(game.replay.has_value());
        audited.push_back(game.audit.has_value());
        if (game.replay) {
          EXPECT_EQ(game.replay->match_hash, game.result.hash) << job.index;
        }
        return true;
      });
  ASSERT_EQ(replayed.size(), static_cast<std::size_t>(s.size()));
  for (std::size_t i = 0; i < replayed.size(); ++i) {
    EXPECT_EQ(replayed[i], i % 3 == 0) << i;
    EXPECT_EQ(audited[i], i % 2 == 0) << i;
  }
}

}  // namespace
}  // namespace pitchlab
