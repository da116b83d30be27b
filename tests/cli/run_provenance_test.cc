// What a run records of how it was made: the manifest's command is the command line as
// given, every flag in order and shell-quoted, and running it again resumes the same
// run; summary.md states every match condition not at its default and quotes no flag
// that changes no result (--threads, --out, --quiet, --json, --replay-dir), so two runs
// that differ only in those write the same summary.md; and a scratch folder a killed
// run left in OUT is gone after the next run there, whose results are unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "base/text_file.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::Contains;
using testing::RunPitchlab;

std::string Read(const fs::path& p) { return ReadTextFile(p.string(), "test output"); }

std::string ManifestCommand(const fs::path& out) {
  return nlohmann::json::parse(Read(out / "manifest.json"))["command"].get<std::string>();
}

const char* kTournament =
    "kind = \"tournament\"\nseed = 2\npairs = 2\nminutes = 0.05\n"
    "[tournament]\nentrants = [\"chaser\", \"wall\"]\n";

TEST(RunProvenance, TheManifestRecordsTheWholeCommandAndItRunsAgain) {
  const fs::path dir = testing::FreshTestDir("run_provenance");
  const std::string cfg = testing::WriteConfig(dir, "t", kTournament);
  const std::string out = (dir / "a b").string();  // a folder that needs quoting
  const std::string args = "run " + cfg +
                           " --pairs 1 --minutes 0.1 --set 'title=\"two words\"' "
                           "--match camera.position_noise=0.001 --seed 4 --threads 1 "
                           "--quiet --out '" +
                           out + "'";
  const auto r = RunPitchlab(args);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string command = ManifestCommand(out);
  // Before: "pitchlab run CONFIG --out OUT --threads 1", the overrides dropped.
  EXPECT_EQ(command, "pitchlab " + args) << command;
  // It runs again as it is: the same run, resumed whole.
  const std::string summary = Read(fs::path(out) / "summary.md");
  const auto again =
      RunPitchlab(command.substr(std::string("pitchlab ").size()), true, dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(Contains(again.out, "0 games played, 2 resumed")) << again.out;
  EXPECT_EQ(Read(fs::path(out) / "summary.md"), summary);
  // A shortcut's too, and each seed's manifest of a --seeds run.
  const fs::path m = dir / "m";
  const std::string match =
      "match --home chaser --away wall --games 2 --minutes 0.05 --match "
      "camera.latency_ticks=1 --seed 3 --quiet --threads 2 --out " +
      m.string();
  ASSERT_EQ(RunPitchlab(match).exit_code, 0);
  EXPECT_EQ(ManifestCommand(m), "pitchlab " + match);
  const fs::path s = dir / "s";
  const std::string seeds =
      "run " + cfg + " --pairs 1 --seeds 1,2 --quiet --out " + s.string();
  ASSERT_EQ(RunPitchlab(seeds).exit_code, 0);
  EXPECT_EQ(ManifestCommand(s / "seed-2"), "pitchlab " + seeds);
}

TEST(RunProvenance, SummariesQuoteNoMachineFlagsAndStateEveryOtherCondition) {
  const fs::path dir = testing::FreshTestDir("run_provenance");
  const std::string match =
      "match --home chaser --away wall --games 2 --minutes 0.05 "
      "--match camera.position_noise=0.002 --match field=vsss --match "
      "field.goal_width=0.3 --seed 3 --keep-replays none";
  ASSERT_EQ(RunPitchlab(match + " --quiet --threads 1 --out " + (dir / "a").string() +
                        " --replay-dir " + (dir / "r1").string())
                .exit_code,
            0);
  ASSERT_EQ(RunPitchlab(match + " --json --threads=2 --out=" + (dir / "b").string() +
                        " --replay-dir=" + (dir / "r2").string())
                .exit_code,
            0);
  const std::string md = Read(dir / "a" / "summary.md");
  // Before: the command quoted with its --threads and --out, so the two differed.
  EXPECT_EQ(md, Read(dir / "b" / "summary.md"));
  EXPECT_TRUE(Contains(md, "Command `pitchlab " + match + "` (kind series"))
      << "every flag that defines the run stays, in order\n"
      << md;
  // Before: no word of the conditions (a noisy camera read like a clean one).
  EXPECT_TRUE(Contains(md,
                       "Match conditions other than the defaults (`pitchlab "
                       "conditions`): `field` = vsss (default mirosot), "
                       "`field.goal_width` = 0.3 m (the vsss preset's 0.4 m), "
                       "`camera.position_noise` = 0.002 m (default 0 m)."))
      << md;
  // A config's [match] in a `run`, and --match over it: every kind's summary says so.
  const std::string cfg = testing::WriteConfig(
      dir, "t", std::string(kTournament) + "[match]\ncamera.latency_ticks = 2\n");
  ASSERT_EQ(RunPitchlab("run " + cfg +
                        " --match referee.stalemate_time=5 --quiet --threads 1 --out " +
                        (dir / "c").string())
                .exit_code,
            0);
  ASSERT_EQ(RunPitchlab("run " + cfg +
                        " --match referee.stalemate_time=5 --quiet "
                        "--threads 2 --out " +
                        (dir / "d").string())
                .exit_code,
            0);
  const std::string tmd = Read(dir / "c" / "summary.md");
  EXPECT_EQ(tmd, Read(dir / "d" / "summary.md"));
  EXPECT_TRUE(Contains(tmd,
                       "`referee.stalemate_time` = 5 s (default 10 s), "
                       "`camera.latency_ticks` = 2 ticks (default 0 ticks)."))
      << tmd;
  // At the defaults: no such sentence (a committed result's summary is unchanged).
  ASSERT_EQ(RunPitchlab("match --home chaser --away wall --games 2 --minutes 0.05 "
                        "--quiet --out " +
                        (dir / "e").string())
                .exit_code,
            0);
  const std::string plain = Read(dir / "e" / "summary.md");
  EXPECT_FALSE(Contains(plain, "Match conditions")) << plain;
}

TEST(RunProvenance, AScratchFolderAKilledRunLeftIsGoneAfterTheNextRun) {
  const fs::path dir = testing::FreshTestDir("run_provenance");
  const std::string match =
      "match --home chaser --away wall --games 2 --minutes 0.05 --quiet --out ";
  ASSERT_EQ(RunPitchlab(match + (dir / "clean").string()).exit_code, 0);
  const auto plant = [](const fs::path& out) {
    fs::create_directories(out / "scratch" / "team-123-0");
    WriteFileAtomically((out / "scratch" / "team-123-0" / "log.txt").string(), "x\n");
  };
  // A resumed run: the folder of a finished run with a killed run's scratch in it.
  fs::copy(dir / "clean", dir / "resumed", fs::copy_options::recursive);
  plant(dir / "resumed");
  const auto r = RunPitchlab(match + (dir / "resumed").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir / "resumed" / "scratch"));
  // A fresh run into a folder holding only a scratch folder.
  plant(dir / "fresh");
  ASSERT_EQ(RunPitchlab(match + (dir / "fresh").string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "fresh" / "scratch"));
  for (const char* f : {"games.jsonl", "summary.json", "summary.md", "games.csv"}) {
    EXPECT_EQ(Read(dir / "resumed" / f), Read(dir / "clean" / f)) << f;
    EXPECT_EQ(Read(dir / "fresh" / f), Read(dir / "clean" / f)) << f;
  }
}

// The physics preset is stated like the field preset: the preset against the default,
// an explicit key against the preset's value. And a tournament's console names the
// replay folder it was given (it said OUT/replays whatever --replay-dir was).
TEST(RunProvenance, SummariesStateThePhysicsPresetAndTheConsoleTheReplayFolder) {
  const fs::path dir = testing::FreshTestDir("run_provenance_physics");
  const auto r = RunPitchlab(
      "tournament --entrants 'chaser;wall' --pairs 1 --minutes 0.05 --match "
      "physics=firasim --match robot.mass=3 --keep-replays all --out " +
      (dir / "out").string() + " --replay-dir " + (dir / "kept").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "in " + (dir / "kept").string() + "/job-<index>")) << r.out;
  EXPECT_FALSE(Contains(r.out, (dir / "out").string() + "/replays")) << r.out;
  EXPECT_TRUE(
      Contains(Read(dir / "out" / "summary.md"),
               "`physics` = firasim (default simurosot_2005), `robot.mass` = 3 kg "
               "(the firasim preset's 4.36 kg)"))
      << Read(dir / "out" / "summary.md");
}

}  // namespace
}  // namespace pitchlab
