// The bytes MPI ranks exchange (experiments/run/mpi/wire.h): a game's result comes back
// bit for bit, with the teams' audits when the job asked for them, and a job is rebuilt
// by a rank that parsed no command -- same teams, same match, same seed, same audit
// flag -- or refused, naming what differs; an entrant's base folder travels with it, so
// a rank reads a config's relative paths where rank 0 did; a job that cannot be rebuilt
// from text does not travel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/match_config_json.h"
#include "experiments/run/mpi/wire.h"
#include "experiments/run/play_game.h"
#include "experiments/run/stream/game_stream.h"
#include "tests/engine/team_stats_test_util.h"

namespace pitchlab {
namespace {

Job AJob() {
  MatchConfig m;
  m.half_duration = 3.0;
  const Schedule s(MakeEntrants({"principle(k1=0.123456789012345)", "chaser"}),
                   RoundRobin(2), 2, 77, std::make_shared<const MatchConfig>(m));
  return s.At(3);
}

TEST(ClusterWireTest, AResultComesBackBitForBit) {
  const Job job = AJob();
  MatchResult r = PlayGame(job).result;
  r.stats.team[0].possession = std::nextafter(0.3, 1.0);  // a value text could round
  r.forfeit = Forfeit{1, 42, "library said \"no\"\n"};
  WireWriter w;
  WriteResult(w, r);
  WireReader in(w.bytes());
  const MatchResult back = ReadResult(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(GameJson(job, back).dump(), GameJson(job, r).dump());
  EXPECT_EQ(back.stats.team[0].possession, r.stats.team[0].possession);
  ASSERT_TRUE(back.forfeit.has_value());
  EXPECT_EQ(back.forfeit->reason, r.forfeit->reason);
}

// Every statistic of the table (engine/team_stat_fields.h) travels, bit for bit; the
// derived total is the receiver's sum.
TEST(ClusterWireTest, EveryStatisticComesBack) {
  MatchResult r;
  r.stats.team = {testing::EveryStatNonZero(1), testing::EveryStatNonZero(2)};
  r.stats.ticks = 6000;
  WireWriter w;
  WriteResult(w, r);
  WireReader in(w.bytes());
  const MatchResult back = ReadResult(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(back.stats.team[0], r.stats.team[0]);
  EXPECT_EQ(back.stats.team[1], r.stats.team[1]);
  EXPECT_EQ(back.stats.ticks, r.stats.ticks);
  EXPECT_EQ(back.stats.team[1].TotalFouls(), r.stats.team[1].TotalFouls());
}

TEST(ClusterWireTest, AJobIsRebuiltAndPlaysTheSameGame) {
  const Job job = AJob();
  WireWriter w;
  WriteJob(w, job, MatchConfigJson(*job.match));
  JobDecoder decoder(1);
  WireReader in(w.bytes());
  const Job back = decoder.Read(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(back.index, job.index);
  EXPECT_EQ(back.encounter, job.encounter);
  EXPECT_EQ(back.pair, job.pair);
  EXPECT_EQ(back.side, job.side);
  EXPECT_EQ(back.seed, job.seed);
  EXPECT_EQ(back.home_spec(), job.home_spec());
  EXPECT_EQ(back.home->def->resolved, job.home->def->resolved);
  EXPECT_EQ(MatchConfigJson(*back.match), MatchConfigJson(*job.match));
  EXPECT_EQ(GameJson(back, PlayGame(back).result).dump(),
            GameJson(job, PlayGame(job).result).dump());
}

TEST(ClusterWireTest, AnAuditedJobTravelsAndItsAuditsComeBackBitForBit) {
  Job job = AJob();
  job.audit = true;
  ASSERT_TRUE(JobTravels(job));
  WireWriter w;
  WriteJob(w, job, MatchConfigJson(*job.match));
  JobDecoder decoder(1);
  WireReader in(w.bytes());
  const Job back = decoder.Read(in);
  EXPECT_TRUE(in.done());
  EXPECT_TRUE(back.audit);
  PlayedGame game = PlayGame(back);
  ASSERT_TRUE(game.audit.has_value());
  (*game.audit)[1].distance[2] = std::nextafter(1.5, 2.0);
  (*game.audit)[0].first_violation = "tick 3: robot 1 wheel speed nan";
  (*game.audit)[0].violations = 2;
  WireWriter out;
  WritePlayed(out, game);
  WireReader got(out.bytes());
  const PlayedGame returned = ReadPlayed(got);
  EXPECT_TRUE(got.done());
  EXPECT_EQ(GameJson(job, returned.result).dump(), GameJson(job, game.result).dump());
  ASSERT_TRUE(returned.audit.has_value());
  for (int t = 0; t < kTeams; ++t) {
    const TeamAudit& a = (*returned.audit)[t];
    const TeamAudit& b = (*game.audit)[t];
    EXPECT_EQ(a.ticks, b.ticks);
    EXPECT_EQ(a.moving_robot_ticks, b.moving_robot_ticks);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.violations, b.violations);
    EXPECT_EQ(a.first_violation, b.first_violation);
  }
  // Without the flag, no audits either way.
  job.audit = false;
  WireWriter plain;
  WritePlayed(plain, PlayGame(job));
  WireReader p(plain.bytes());
  EXPECT_FALSE(ReadPlayed(p).audit.has_value());
  EXPECT_TRUE(p.done());
}

TEST(ClusterWireTest, AJobWithAScriptedStartOrAReplayWantedDoesNotTravel) {
  Job job = AJob();
  job.start = std::make_shared<const ScriptedStart>();
  EXPECT_FALSE(JobTravels(job));
  WireWriter w;
  EXPECT_THROW(WriteJob(w, job, MatchConfigJson(*job.match)), std::logic_error);
  job = AJob();
  job.return_replay = true;
  EXPECT_FALSE(JobTravels(job));
  job = AJob();
  job.tick_limit = 10;
  EXPECT_FALSE(JobTravels(job));
}

TEST(ClusterWireTest, ARankThatResolvesATeamDifferentlyRefusesTheJob) {
  Job job = AJob();
  StrategyDef other = *job.home->def;
  other.resolved += "x";  // what rank 0 resolved, as if its files differed
  job.home = std::make_shared<const Entrant>(
      Entrant{job.home->spec, std::make_shared<const StrategyDef>(other)});
  WireWriter w;
  WriteJob(w, job, MatchConfigJson(*job.match));
  JobDecoder decoder(2);
  WireReader in(w.bytes());
  try {
    decoder.Read(in);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 2 resolves"), std::string::npos)
        << e.what();
  }
  WireReader cut(std::string_view(w.bytes()).substr(0, 20));
  EXPECT_THROW(decoder.Read(cut), std::runtime_error);
}

TEST(ClusterWireTest, AJobCarriesEachEntrantsBaseFolder) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::absolute(fs::path(::testing::TempDir()) / "pitchlab_wire_base");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "keeper_line = 0.08\n";
  ASSERT_FALSE(fs::exists("p.toml"));  // only the base folder has it
  MatchConfig m;
  m.half_duration = 3.0;
  const Schedule s(MakeEntrants({"chaser(params=p.toml)", "wall"}, dir.string()),
                   RoundRobin(2), 1, 5, std::make_shared<const MatchConfig>(m));
  const Job job = s.At(0);
  WireWriter w;
  WriteJob(w, job, MatchConfigJson(*job.match));
  JobDecoder decoder(1);
  WireReader in(w.bytes());
  const Job back = decoder.Read(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(back.home_spec(), "chaser(params=p.toml)");
  EXPECT_EQ(back.home->def->base_dir, dir.string());
  EXPECT_EQ(back.home->def->values.GetDouble("keeper_line"), 0.08);
  EXPECT_EQ(back.home->def->resolved, job.home->def->resolved);
  EXPECT_EQ(back.away->def->base_dir, dir.string());
  EXPECT_EQ(GameJson(back, PlayGame(back).result).dump(),
            GameJson(job, PlayGame(job).result).dump());

  // A rank that reads the spec from elsewhere cannot find the file: refused, named.
  StrategyDef moved = *job.home->def;
  moved.base_dir = (dir / "missing").string();
  Job other = job;
  other.home = std::make_shared<const Entrant>(
      Entrant{job.home->spec, std::make_shared<const StrategyDef>(moved)});
  WireWriter w2;
  WriteJob(w2, other, MatchConfigJson(*other.match));
  WireReader in2(w2.bytes());
  try {
    decoder.Read(in2);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 cannot resolve"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find((dir / "missing" / "p.toml").string()),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pitchlab
