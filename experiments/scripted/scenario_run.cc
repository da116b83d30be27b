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
  s.clock = f.start_seconds;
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

TickRecord ScenarioStartRecord(const ScenarioFile& f) {
  TickRecord r;
  r.half = static_cast<std::uint8_t>(f.half - 1);
  if (f.kickoff_team) return r;  // the kick-off placement: everything at rest
  r.ball = f.ball_pos;
  r.ball_vel = f.ball_vel;
  for (int t = 0; t < kTeams; ++t) {
    for (int k = 0; k < kRobotsPerTeam; ++k) {
      r.robot_pos[t][k] = f.teams[t].robots[k].pos;
      r.robot_heading[t][k] = f.teams[t].robots[k].heading;
      r.robot_vel[t][k] = f.teams[t].robots[k].vel;
    }
  }
  return r;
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
  out.measures =
      MeasureScenario(f.measures, ScenarioStartRecord(f), out.replay, f.match.Dt());
  return out;
}

}  // namespace pitchlab
