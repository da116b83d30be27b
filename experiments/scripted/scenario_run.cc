#include "experiments/scripted/scenario_run.h"

#include <cmath>
#include <memory>

#include "experiments/scripted/held_wheels_team.h"

namespace pitchlab {
namespace {

std::unique_ptr<Team> MakeScenarioTeam(const ScenarioTeam& t) {
  HeldWheelsTeam::HeldWheels held;
  for (int r = 0; r < kRobotsPerTeam; ++r) held[r] = t.robots[r].wheels;
  return std::make_unique<HeldWheelsTeam>(held, t.def ? t.def->Make() : nullptr);
}

}  // namespace

WorldState ScenarioStartState(const ScenarioFile& f, const MatchConfig& config,
                              const WorldState& base) {
  WorldState s = base;
  s.half = f.half - 1;
  // The second half's clock starts where the first half ends, so the match's half-time
  // whistle (at tick TicksPerHalf) falls inside a scenario only on its last tick, when
  // it lasts the whole half (300 s): that scenario ends with the half_time (full_time)
  // call.
  s.tick = f.half == 2 ? config.TicksPerHalf() : 0;
  s.time = static_cast<double>(s.tick) * config.Dt();
  s.score = {0, 0};
  s.ball.pos = f.ball_pos;
  s.ball.vel = f.ball_vel;
  for (int t = 0; t < kTeams; ++t) {
    if (!f.teams[t].robots_given) continue;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const ScenarioRobot& robot = f.teams[t].robots[r];
      s.robots[t][r] = BodyState{robot.pos, robot.heading, robot.vel, 0.0};
    }
  }
  return s;
}

ScenarioOutcome RunScenario(const ScenarioFile& f) {
  const MatchConfig config;
  std::unique_ptr<Team> home = MakeScenarioTeam(f.teams[kHome]);
  std::unique_ptr<Team> away = MakeScenarioTeam(f.teams[kAway]);
  Match match(config, *home, *away, f.seed);
  match.RecordReplay(true);
  match.StartFrom(ScenarioStartState(f, config, match.world()), f.kickoff_team);
  const std::int64_t ticks = std::max<std::int64_t>(1, std::llround(f.seconds * config.decision_hz));
  for (std::int64_t i = 0; i < ticks && match.Step(); ++i) {
  }
  ScenarioOutcome out;
  out.result = match.Result();
  out.replay = match.TakeReplay();
  return out;
}

}  // namespace pitchlab
