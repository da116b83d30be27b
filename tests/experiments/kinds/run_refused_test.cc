// A refused run leaves no trace (experiments/kinds/experiment_runner.h): every check
// that can refuse it comes before anything is written, and a run that still ends in an
// error before its first game removes what it made (the games.jsonl header, the folders
// it created); a folder that held anything keeps it, and recorded games are never
// removed. End to end for `run`, `match` and `tournament`, and with a kind that refuses
// inside its run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/text_file.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/run/game_run.h"
#include "experiments/run/job.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

// Every name in `dir`, hidden ones too, sorted ("" entries for none).
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    names.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A kind that plays `games` games of chaser vs wall into its stream, then refuses.
class RefusingKind final : public Kind {
 public:
  explicit RefusingKind(std::int64_t games) : games_(games) {}
  std::string_view name() const override { return "refusing"; }
  std::string_view summary() const override { return "refuses inside its run"; }
  std::vector<const KeyInfo*> Keys() const override { return {}; }
  std::shared_ptr<const KindSection> Read(const TomlSection&,
                                          const SectionReading&) const override {
    return std::make_shared<SectionOf<int>>();
  }
  nlohmann::ordered_json Resolved(const KindSection&,
                                  const ExperimentConfig&) const override {
    return nlohmann::ordered_json::object();
  }
  std::vector<std::string> Specs(const KindSection&) const override { return {}; }
  KindOutput Run(const KindSection&, const RunContext& ctx) const override {
    GameRun run({{"refusing", games_}}, ctx.RunnerOptions());
    if (games_ > 0) {
      auto match = std::make_shared<MatchConfig>();
      match->half_duration = 1.5;
      const Schedule schedule(MakeEntrants({"chaser", "wall"}), {{0, 1, nullptr}}, games_,
                              1, match);
      run.Play(schedule, 0, games_,
               [](const Job&, const nlohmann::ordered_json&) { return true; });
    }
    throw std::invalid_argument("refused inside the run");
  }

 private:
  std::int64_t games_;
};

ExperimentConfig RefusingConfig(const RefusingKind& kind) {
  ExperimentConfig c;
  c.name = "refusing";
  c.kind = &kind;
  c.section = std::make_shared<SectionOf<int>>();
  return c;
}

RunOptions Into(const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  o.threads = 1;
  o.progress = false;
  return o;
}

TEST(RunRefused, ARefusalBeforeTheFirstGameLeavesNoFolderAndNoHeader) {
  const fs::path dir = testing::FreshTestDir("run_refused");
  const RefusingKind kind(0);
  const fs::path out = dir / "a" / "b" / "out";
  EXPECT_THROW(RunExperiment(RefusingConfig(kind), Into(out)), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "a")) << "the folders the run made stay behind";
}

TEST(RunRefused, AFolderThatHeldSomethingKeepsItAndOnlyIt) {
  const fs::path dir = testing::FreshTestDir("run_refused");
  const RefusingKind kind(0);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  WriteFileAtomically((out / "notes.txt").string(), "mine\n");
  EXPECT_THROW(RunExperiment(RefusingConfig(kind), Into(out)), std::invalid_argument);
  EXPECT_EQ(Names(out), std::vector<std::string>{"notes.txt"});
  EXPECT_EQ(ReadTextFile((out / "notes.txt").string(), "t"), "mine\n");
}

TEST(RunRefused, GamesRecordedBeforeAnErrorAreKept) {
  const fs::path dir = testing::FreshTestDir("run_refused");
  const RefusingKind kind(2);
  const fs::path out = dir / "out";
  EXPECT_THROW(RunExperiment(RefusingConfig(kind), Into(out)), std::invalid_argument);
  const std::string stream = ReadTextFile((out / "games.jsonl").string(), "t");
  EXPECT_EQ(std::count(stream.begin(), stream.end(), '\n'), 3) << "header and 2 games";
}

class RunRefusedCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("run_refused_cli"); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  // `pitchlab ARGS` fails saying `part`, and the folder holds what it held before.
  void ExpectNoTrace(const std::string& args, const std::string& part) const {
    const std::vector<std::string> before = Names(dir_);
    const auto r = testing::RunPitchlab(args, /*merge_stderr=*/true);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out;
    EXPECT_TRUE(Contains(r.out, part)) << args << "\nmissing: " << part << "\n" << r.out;
    EXPECT_EQ(Names(dir_), before) << args << "\n" << r.out;
  }
  fs::path dir_;
};

TEST_F(RunRefusedCli, RefusedRunMatchAndTournamentLeaveNoFolderAndNoFile) {
  WriteFileAtomically(P("a_file"), "not a folder\n");
  // A tuning run whose optimizer refuses its options, and one whose budget pays for no
  // generation (before: each left OUT/games.jsonl with its header).
  const std::string tune =
      "kind = \"tune\"\nseed = 5\npairs = 1\nminutes = 0.05\n"
      "[tune]\nstrategy = \"principle\"\nparams = [\"k1\"]\nopponents = [\"wall\"]\n";
  const std::string bad_option =
      testing::WriteConfig(dir_, "bad_option",
                           tune +
                               "budget_games = 40\nalgorithm = \"cmaes\"\n"
                               "algorithm_options = { bogus = 1 }\n");
  const std::string small_budget =
      testing::WriteConfig(dir_, "small_budget", tune + "budget_games = 4\n");
  ExpectNoTrace("run " + bad_option + " --quiet --out " + P("out/nested"), "bogus");
  ExpectNoTrace("run " + small_budget + " --quiet --out " + P("out"), "budget_games");
  ExpectNoTrace("run " + small_budget + " --quiet --seeds 1,2 --out " + P("out"),
                "budget_games");
  // A replay folder that cannot be made (before: refused at the first replay, the
  // stream's header written).
  ExpectNoTrace(
      "match --home chaser --away wall --games 2 --minutes 0.05 --quiet "
      "--keep-replays all --replay-dir " +
          P("a_file/replays") + " --out " + P("out"),
      "no replay folder");
  ExpectNoTrace(
      "tournament --entrants 'chaser;wall' --pairs 1 --minutes 0.05 --quiet "
      "--keep-replays all --replay-dir " +
          P("a_file") + " --out " + P("out/t"),
      "is not a folder");
  // A folder of another run's games: refused, and that folder is left as it was.
  ASSERT_EQ(testing::RunPitchlab("match --home chaser --away wall --games 2 --minutes "
                                 "0.05 --quiet --out " +
                                 P("done"))
                .exit_code,
            0);
  ExpectNoTrace(
      "match --home chaser --away idle --games 2 --minutes 0.05 --quiet --out " +
          P("done"),
      "different run");
}

}  // namespace
}  // namespace pitchlab
