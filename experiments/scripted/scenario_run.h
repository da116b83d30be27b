// Plays a scenario file (experiments/scripted/scenario_file.h) through the one runner
// (experiments/run/batch_runner.h) under the file's match conditions: its two teams
// (held wheels over the spec's strategy) are the entrants of a two-entrant schedule,
// and its one game is that schedule's job 0 with the file's scripted start (Match::
// StartFrom: a referee that remembers nothing) and `seconds` of match time as its
// tick limit, recording the replay.
//
// THE SEED: the file's `seed` is the run seed of that schedule (experiments/run/job.h,
// the seed contract), so the match is played with SeedFor(seed, PairIndex(0, 1, 0)),
// the seed of game 1 of `pitchlab match --seed <seed>`. Deterministic: the same file
// gives the same outcome, replay and hash.
#pragma once

#include "engine/match.h"
#include "engine/replay.h"
#include "experiments/run/job.h"
#include "experiments/scripted/scenario_file.h"
#include "experiments/scripted/scenario_measure.h"

namespace pitchlab {

struct ScenarioOutcome {
  MatchResult result;                    // score, statistics, hash, ticks played, forfeit
  Replay replay;                         // every tick, with its call
  std::vector<MeasuredFigure> measures;  // the file's [[measure]] tables, in order
};

// The file's start: its poses and velocities (a team without [[home]]/[[away]] tables
// keeps the match's placement), the half, the kick-off.
ScriptedStart ScenarioStart(const ScenarioFile& f);
// The file's start as a tick record (t = 0): its ball and robot poses and velocities,
// turn rates 0 -- the first point of every measured series (a kick-off start: all at
// rest, as its placement puts them).
TickRecord ScenarioStartRecord(const ScenarioFile& f);
// The scenario's one job, as described above.
Job ScenarioJob(const ScenarioFile& f);

ScenarioOutcome RunScenario(const ScenarioFile& f);

}  // namespace pitchlab
