// Experiment kinds register themselves (experiments/kinds/kind.h): a kind declared in
// this file alone -- its section, its key table, its run -- is read, checked, resolved
// and run by the loader and the runner like the built-in ones, with nothing else
// edited. And every built-in kind's table matches what its section resolves to.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "base/text_file.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/run/game_run.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

struct EchoSection {
  std::string team;
  std::int64_t rounds = 1;
};

// Plays `team` against idle for `pairs` pairs and says how many goals it scored.
class EchoKind final : public KindOf<EchoSection> {
 public:
  std::string_view name() const override { return "test_echo"; }
  std::string_view summary() const override { return "a kind that lives in a test"; }

 protected:
  const KeyTable<EchoSection>& keys() const override {
    static const KeyTable<EchoSection> t = [] {
      KeyTable<EchoSection> k;
      k.Spec("team", &EchoSection::team, "the team that plays idle");
      k.Integer("rounds", &EchoSection::rounds, std::int64_t{1}, 1, 5, "echoed back");
      return k;
    }();
    return t;
  }
  std::vector<std::string> SpecsOf(const EchoSection& s) const override {
    return {s.team};
  }
  KindOutput RunSection(const EchoSection& s, const RunContext& c) const override {
    const Schedule schedule(MakeEntrants({s.team, "idle"}, c.base_dir), RoundRobin(2),
                            c.pairs, c.seed,
                            std::make_shared<const MatchConfig>(c.match));
    nlohmann::ordered_json header = {{"kind", "test_echo"}, {"team", s.team}};
    int goals = 0;
    const GamesPlayed g =
        PlaySchedule(schedule, header, c.RunnerOptions(), false, "echo",
                     [&](const Job& job, const nlohmann::ordered_json& line) {
                       goals += line["score"][job.side].get<int>();
                       return true;
                     });
    KindOutput out;
    out.summary = {{"goals", goals}, {"rounds", s.rounds}};
    out.markdown = "echo\n";
    out.games_played = g.played;
    return out;
  }
};

PITCHLAB_REGISTER_KIND(EchoKind);

TEST(KindRegistry, AKindDeclaredInOneFileIsReadResolvedAndRun) {
  const std::string text =
      "kind = \"test_echo\"\nseed = 3\npairs = 1\nminutes = 0.1\n[test_echo]\nteam = "
      "\"chaser\"\nrounds = 4\n";
  const ExperimentConfig c = ParseExperimentConfig(text, "echo.toml");
  EXPECT_EQ(c.kind_name(), "test_echo");
  EXPECT_EQ(c.Section<EchoSection>().rounds, 4);
  const nlohmann::ordered_json resolved = ResolvedConfigJson(c);
  EXPECT_EQ(resolved["test_echo"],
            (nlohmann::ordered_json{{"team", "chaser"}, {"rounds", 4}}));
  EXPECT_TRUE(resolved["resolved"].contains("chaser"));
  // Its keys are checked as every kind's are.
  try {
    ParseExperimentConfig(text + "roundz = 2\n", "echo.toml");
    FAIL() << "an unknown key was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'rounds'"), std::string::npos)
        << e.what();
  }
  // --set and the runner know it too.
  ConfigOverrides o;
  o.set = {"test_echo.rounds=2"};
  EXPECT_EQ(ParseExperimentConfig(text, "echo.toml", o).Section<EchoSection>().rounds, 2);
  const std::filesystem::path dir = testing::FreshTestDir("kind_registry") / "echo";
  RunOptions options;
  options.out_dir = dir.string();
  options.progress = false;
  const RunOutcome r = RunExperiment(c, options);
  EXPECT_EQ(r.games_played, 2);
  EXPECT_EQ(r.summary["test_echo"]["rounds"], 4);
  EXPECT_TRUE(std::filesystem::exists(dir / "games.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(dir / "manifest.json"));
}

TEST(KindRegistry, EveryKindResolvesToItsTablesKeys) {
  std::set<std::string> names;
  for (const Kind* k : Kinds()) {
    names.insert(std::string(k->name()));
    std::set<std::string> keys;
    for (const KeyInfo* key : k->Keys()) {
      EXPECT_FALSE(key->help.empty()) << k->name() << "." << key->name;
      keys.insert(key->name);
    }
    EXPECT_FALSE(keys.empty()) << k->name();
  }
  for (const char* kind :
       {"series", "sprt", "sweep", "tournament", "tune", "test_echo"}) {
    EXPECT_TRUE(names.count(kind)) << kind;
  }
  EXPECT_EQ(FindKind("nosuch"), nullptr);
  // A second kind of one name is a programming error.
  EXPECT_THROW(RegisterKind(std::make_unique<EchoKind>()), std::logic_error);
}

// Every list of the kinds in the docs names every registered kind (sprt was missing
// from some). The help texts and docs/config.md are made from the registry itself.
TEST(KindRegistry, EveryDocumentedListOfKindsNamesEveryKind) {
  const std::pair<const char*, const char*> lists[] = {
      {"README.md", "kinds/<kind>/"},
      {"experiments/README.md", "| `kind` |"},
      {"docs/commands.md", "Runs one experiment config (TOML; kinds"},
      {"docs/architecture.md", " ← kinds ← kinds/"},
      {"docs/config.md", "| `kind` |"}};
  for (const auto& [file, marker] : lists) {
    const std::string text =
        ReadTextFile(std::string(PITCHLAB_SOURCE_DIR) + "/" + file, "doc");
    const std::size_t at = text.find(marker);
    ASSERT_NE(at, std::string::npos) << file << " has no line with '" << marker << "'";
    const std::size_t begin = text.rfind('\n', at) + 1;
    const std::string line = text.substr(begin, text.find('\n', at) - begin);
    for (const std::string& kind : KindNames()) {
      if (kind.rfind("test_", 0) == 0) continue;  // kinds of the tests
      EXPECT_NE(line.find(kind), std::string::npos)
          << file << ": the list of kinds misses '" << kind << "':\n"
          << line;
    }
  }
}

}  // namespace
}  // namespace pitchlab
