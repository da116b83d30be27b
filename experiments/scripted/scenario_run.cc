#include "experiments/scripted/scenario_run.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "experiments/run/batch_runner.h"
#include "experiments/scripted/held_wheels_team.h"

namespace pitchlab {
namespace {

EntrantPtr ScenarioEntrant(const ScenarioTeam& t) {
  HeldWheels held;
  for (int r = 0; r < kRobotsPerTeam; ++r) held[r] = t.robots[r].wheels;
  return MakeEntrant(HeldWheelsDef(held, t.def));
}

}  // namespace

ScriptedStart ScenarioStart(const ScenarioFile& f) {
  ScriptedStart s;
  s.half = f.half - 1;
  s.ball = BallState{f.ball_pos, f.ball_vel};
  for (int t = 0; t < kTeams; ++t) {
    if (!f.teams[t].robots_given) continue;
    std::array<BodyState, kRobotsPerTeam> robots{};
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const ScenarioRobot& robot = f.teams[t].robots[r];
      robots[r] = BodyState{robot.pos, robot.heading, robot.vel, 0.0};
    }
    s.robots[t] = robots;
  }
  s.kickoff_team = f.kickoff_team;
  return s;
}

Job ScenarioJob(const ScenarioFile& f) {
  const auto config = std::make_shared<const MatchConfig>(f.match);
  const Schedule schedule(
      {ScenarioEntrant(f.teams[kHome]), ScenarioEntrant(f.teams[kAway])}, RoundRobin(2),
      1, f.seed, config);
  Job job = schedule.At(0);
  job.start = std::make_shared<const ScriptedStart>(ScenarioStart(f));
  job.tick_limit =
      std::max<std::int64_t>(1, std::llround(f.seconds * config->decision_hz));
  job.return_replay = true;
  return job;
}

ScenarioOutcome RunScenario(const ScenarioFile& f) {
  const Job job = ScenarioJob(f);
  BatchOptions options;
  options.threads = 1;
  ScenarioOutcome out;
  RunBatch(
      1, [&](std::int64_t) { return job; }, options,
      [&](const Job&, const PlayedGame& game) {
        out.result = game.result;
        out.replay = *game.replay;
        return true;
      });
  return out;
}

}  // namespace pitchlab
