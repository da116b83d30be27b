// Pushing the goalkeeper into its goal, in the physics: an attacker on held wheels
// drives into the away goalkeeper (in its goal area, idle), directly with the ball
// behind the keeper or through the ball in front of it, over a grid of run-ups, speeds
// and offsets. However the ball goes in, the goal must never count: the referee
// disallows it (kDisallowedGoal for the pushing team, never an own goal) or calls the
// charge before it (engine/referee/RULES.md, Disallowed goal).
#include <gtest/gtest.h>

#include <optional>
#include <sstream>

#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ParkedWorld;
using testing::ScriptedTeam;

struct PushOutcome {
  std::optional<Call> call;  // the first call, if any
};

// Home robot 1 drives straight at +x (away's goal in the first half) at `speed` m/s from
// `run_up` m behind the contact; the away keeper stands `depth` m off its goal line at
// y = 0; the ball is in front of the keeper (`through_ball`) or behind it; the attacker
// is `offset` m off the keeper's centre line.
PushOutcome Push(bool through_ball, double run_up, double speed, double offset) {
  MatchConfig c;
  c.referee.stalemate_time = 1000.0;
  ScriptedTeam home([speed](const TeamView&) {
    TeamCommand cmd;
    cmd.wheels[1] = {speed, speed};
    return cmd;
  });
  ScriptedTeam away;  // idle: the keeper stands where it is put
  Match match(c, home, away, 7);
  WorldState w = ParkedWorld(c);
  const double hl = c.field.HalfLength();
  const double half_robot = 0.5 * c.robot.size;
  const double r = c.ball.radius;
  const double depth = through_ball ? 0.05 : 0.10;
  const Vec2 keeper{hl - depth, 0.0};
  w.robots[kAway][0].pos = keeper;
  w.robots[kAway][0].heading = 0.5 * kPi;
  double front = keeper.x - half_robot;  // the face the attacker meets
  if (through_ball) {
    w.ball.pos = {front - r - 0.001, 0.0};
    front = w.ball.pos.x - r;
  } else {
    w.ball.pos = {keeper.x + half_robot + r + 0.001, 0.0};
  }
  w.robots[kHome][1].pos = {front - half_robot - 0.002 - run_up, offset};
  w.robots[kHome][1].heading = 0.0;
  match.SetWorldState(w);
  PushOutcome out;
  for (int tick = 0; tick < 4 * 60 && !out.call; ++tick) {
    match.Step();
    out.call = match.last_call();
  }
  return out;
}

TEST(KeeperPush, AGoalPushedInThroughTheGoalkeeperNeverCounts) {
  int cases = 0, disallowed = 0, fouls = 0;
  for (bool through_ball : {false, true}) {
    for (double run_up : {0.0, 0.05, 0.15, 0.30}) {
      for (double speed : {0.8, 1.6, 2.9}) {
        for (double offset : {-0.02, 0.0, 0.02}) {
          const PushOutcome out = Push(through_ball, run_up, speed, offset);
          std::ostringstream what;
          what << (through_ball ? "through the ball" : "direct") << ", run-up " << run_up
               << " m, " << speed << " m/s, offset " << offset << " m";
          ++cases;
          if (!out.call) continue;  // the keeper held: no goal, nothing to call
          const Call& call = *out.call;
          EXPECT_NE(call.kind, CallKind::kGoal)
              << what.str() << ": a goal for team " << call.team
              << (call.own_goal ? " (own goal)" : "");
          if (call.kind == CallKind::kDisallowedGoal) {
            ++disallowed;
            EXPECT_EQ(call.team, kHome) << what.str();
            EXPECT_FALSE(call.own_goal) << what.str();
            EXPECT_EQ(call.foul, FoulKind::kGoalkeeperCharge) << what.str();
            EXPECT_EQ(call.restart, RestartKind::kGoalKick) << what.str();
            EXPECT_EQ(call.restart_team, kAway) << what.str();
          } else if (call.kind == CallKind::kFoul) {
            ++fouls;
            EXPECT_EQ(call.foul, FoulKind::kGoalkeeperCharge) << what.str();
            EXPECT_EQ(call.team, kHome) << what.str();
          }
        }
      }
    }
  }
  // The grid must reach the situation it is about: nearly every push is called, as a
  // charge or as a goal disallowed for it (measured: 23 disallowed, 47 charges, 2
  // nothing of 72).
  EXPECT_GT(disallowed, cases / 5) << disallowed << " disallowed of " << cases;
  EXPECT_GE(disallowed + fouls, cases * 9 / 10)
      << disallowed << " disallowed, " << fouls << " charges called of " << cases;
}

}  // namespace
}  // namespace pitchlab
