// A scenario is one job of the runner (experiments/scripted/scenario_run.h): its seed
// follows the seed contract with the file's seed as the run seed, it carries its
// scripted start, tick limit and held-wheel teams, it is played by this process only,
// and RunScenario plays exactly that job.
#include "experiments/scripted/scenario_run.h"

#include <gtest/gtest.h>

#include <string>

#include "base/rng.h"
#include "experiments/run/mpi/wire.h"
#include "experiments/run/play_game.h"
#include "experiments/scripted/held_wheels_team.h"

namespace pitchlab {
namespace {

const char* kKickOff =
    "seconds = 0.5\nkickoff = \"away\"\nseed = 9\naway_spec = \"chaser\"\n";

TEST(ScenarioRun, TheFilesSeedIsTheRunSeedOfTheSeedContract) {
  const ScenarioFile f = ParseScenarioFile(kKickOff, "k.toml");
  const Job job = ScenarioJob(f);
  EXPECT_EQ(job.seed, SeedFor(9, PairIndex(0, 1, 0)));
  // Game 1 of any run's first encounter with run seed 9 (e.g. `pitchlab match --seed 9`).
  const Schedule match(MakeEntrants({"idle", "chaser"}), RoundRobin(2), 1, 9,
                       std::make_shared<const MatchConfig>());
  EXPECT_EQ(job.seed, match.At(0).seed);
  EXPECT_EQ(job.index, 0);
  EXPECT_EQ(job.side, 0);
}

TEST(ScenarioRun, TheJobCarriesTheStartTheTickLimitAndTheTeams) {
  const ScenarioFile f = ParseScenarioFile(kKickOff, "k.toml");
  const Job job = ScenarioJob(f);
  ASSERT_NE(job.start, nullptr);
  EXPECT_EQ(job.start->kickoff_team, kAway);
  EXPECT_EQ(job.start->half, 0);
  EXPECT_EQ(job.tick_limit, 30);  // 0.5 s at 60 Hz
  EXPECT_TRUE(job.return_replay);
  EXPECT_EQ(job.home_spec(), "idle");
  EXPECT_EQ(job.away_spec(), "chaser");
  // Made in code, not from text: another rank could not rebuild it.
  EXPECT_FALSE(JobTravels(job));
}

TEST(ScenarioRun, RunScenarioPlaysThatJob) {
  const ScenarioFile f = ParseScenarioFile(kKickOff, "k.toml");
  const ScenarioOutcome out = RunScenario(f);
  const PlayedGame again = PlayGame(ScenarioJob(f), true);
  EXPECT_EQ(out.result.hash, again.result.hash);
  EXPECT_EQ(out.replay.match_hash, out.result.hash);
  EXPECT_EQ(out.replay.ticks, again.replay->ticks);
  EXPECT_EQ(out.replay.ticks.size(), 30u);
  EXPECT_EQ(out.replay.header.seed, SeedFor(9, PairIndex(0, 1, 0)));
}

TEST(HeldWheels, TheDefinitionNamesItsTeamsAsTheTeamNamesItself) {
  HeldWheels held;
  held[1] = WheelCommand{0.8, 0.8};
  held[3] = WheelCommand{-0.5, 0.5};
  const StrategyDef def = HeldWheelsDef(held, DefineStrategy("chaser(max_speed=1.5)"));
  EXPECT_EQ(def.canonical, "chaser(max_speed=1.5) + held wheels (robots 1, 3)");
  EXPECT_EQ(def.Make()->Name(), def.canonical);
  EXPECT_EQ(HeldWheelsDef(held, nullptr).Make()->Name(), "held wheels (robots 1, 3)");
  EXPECT_EQ(HeldWheelsDef(HeldWheels{}, nullptr).Make()->Name(), "idle");
  EXPECT_EQ(HeldWheelsDef(HeldWheels{}, DefineStrategy("wall")).Make()->Name(), "wall");
  // Each Make() is a team of its own.
  const std::unique_ptr<Strategy> a = def.Make(), b = def.Make();
  EXPECT_NE(a.get(), b.get());
}

}  // namespace
}  // namespace pitchlab
