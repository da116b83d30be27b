// The command line refuses what it must not do, before the first game: a second run
// into a locked folder (naming the holder), inputs that are too large or endless,
// sweeps with too many points however they are given, duplicate entrants, NaN and
// negative numbers, invalid config values an override replaces; and it fails, rather
// than exit 0, when what it prints cannot be written (/dev/full, a closed pipe).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "base/folder_lock.h"
#include "base/text_file.h"
#include "experiments/run/stream/stream_reader.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

class ReliabilityCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("reliability_cli"); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  std::string Config(const std::string& name, const std::string& text) const {
    WriteFileAtomically(P(name + ".toml"), text);
    return P(name + ".toml");
  }
  // Exit code of `pitchlab ARGS` with stdout to `out_to`; its stderr in *err.
  int RunTo(const std::string& args, const std::string& out_to, std::string* err) const {
    const std::string err_file = P("stderr.txt");
    const std::string cmd = std::string(PITCHLAB_BINARY_DIR) + "/pitchlab " + args +
                            " >" + out_to + " 2>" + err_file;
    const int status = std::system(cmd.c_str());
    *err = fs::exists(err_file) ? ReadTextFile(err_file, "stderr") : "";
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Expects `pitchlab ARGS` to fail saying every one of `parts`, with no game played.
  void ExpectRefused(const std::string& args,
                     const std::vector<std::string>& parts) const {
    const auto r = testing::RunPitchlab(args, /*merge_stderr=*/true);
    EXPECT_NE(r.exit_code, 0) << args << "\n" << r.out;
    for (const std::string& part : parts) {
      EXPECT_TRUE(Contains(r.out, part)) << args << "\nmissing: " << part << "\n"
                                         << r.out;
    }
    EXPECT_FALSE(fs::exists(P("out/games.jsonl"))) << args;
  }
  fs::path dir_;
};

const char* kTeams = "match --home chaser --away wall --quiet ";
const std::string kMatch = std::string(kTeams) + "--minutes 0.05 ";

TEST_F(ReliabilityCli, ALockedOutputFolderIsRefusedNamingItsHolder) {
  fs::create_directories(P("out"));
  {
    const FolderLock held(P("out"));  // this test process is the other run
    ExpectRefused(kMatch + "--games 2 --out " + P("out"),
                  {"in use by another run", "pid " + std::to_string(getpid()), " host ",
                   " started "});
    ExpectRefused(
        "tournament --entrants 'chaser;wall' --pairs 1 --minutes 0.05 --quiet "
        "--out " +
            P("out"),
        {"in use by another run"});
  }
  EXPECT_EQ(testing::RunPitchlab(kMatch + "--games 2 --out " + P("out")).exit_code, 0);
  EXPECT_FALSE(fs::exists(P("out/.lock")));  // released and removed at the end
}

TEST_F(ReliabilityCli, TwoRunsAtOnceIntoOneFolderLeaveOneCleanStream) {
  const std::string args =
      std::string(kTeams) + "--games 30 --minutes 0.6 --threads 1 --out " + P("out");
  const std::string first = std::string(PITCHLAB_BINARY_DIR) + "/pitchlab " + args +
                            " >/dev/null 2>&1; echo $? >" + P("first_rc");
  ASSERT_EQ(std::system(("(" + first + ") &").c_str()), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(P("out/.lock")) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto second = testing::RunPitchlab(args, /*merge_stderr=*/true);
  while (!fs::exists(P("first_rc")) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the echo's write
  ASSERT_TRUE(fs::exists(P("first_rc")));
  EXPECT_EQ(ReadTextFile(P("first_rc"), "rc"), "0\n");
  // The second either found the folder locked, or came after the first had finished
  // (then it resumed every game); never did both write at once.
  if (second.exit_code != 0) {
    EXPECT_TRUE(Contains(second.out, "in use by another run (pid ")) << second.out;
  }
  StreamReader reader(P("out/games.jsonl"));
  nlohmann::ordered_json game;
  while (reader.Next(&game)) {
  }
  EXPECT_EQ(reader.problem(), "");
  EXPECT_EQ(reader.games(), 30);
}

TEST_F(ReliabilityCli, EndlessOrHugeInputsAreRefusedAtOnce) {
  ExpectRefused("run /dev/zero --out " + P("out"),
                {"/dev/zero", "larger than the limit"});
  ExpectRefused(
      "match --home 'principle(params=/dev/zero)' --away wall --out " + P("out"),
      {"/dev/zero", "larger than the limit"});
  fs::create_directories(P("folder"));
  ExpectRefused("match --home 'principle(params=" + P("folder") +
                    ")' --away wall --out " + P("out"),
                {"params file", "folder", "directory"});
  ExpectRefused("replay /dev/zero", {"/dev/zero", "bad magic"});
  ExpectRefused("view " + P("folder"), {"folder"});
}

std::string Sweep(const std::string& param) {
  return "kind = \"sweep\"\npairs = 1\nminutes = 0.05\n[sweep]\nstrategy = "
         "\"principle\"\n"
         "opponents = [\"wall\"]\n[[sweep.params]]\nname = \"k1\"\n" +
         param;
}

TEST_F(ReliabilityCli, SweepsAreCappedHoweverTheirPointsAreGiven) {
  const std::string out = " --quiet --out " + P("out");
  ExpectRefused(
      "run " + Config("tiny", Sweep("min = 0.0\nmax = 1.0\nstep = 1e-12\n")) + out,
      {"tiny.toml", "step", "at most 10000 points"});
  ExpectRefused(
      "run " + Config("fine", Sweep("min = 0.0\nmax = 1.0\nstep = 1e-4\n")) + out,
      {"fine.toml", "10001 values"});
  const std::string lhs =
      "kind = \"sweep\"\npairs = 1\nminutes = 0.05\n[sweep]\nstrategy = \"principle\"\n"
      "opponents = [\"wall\"]\ndesign = \"lhs\"\nsamples = 20000\n[[sweep.params]]\n"
      "name = \"k1\"\nmin = 0.0\nmax = 1.0\n";
  ExpectRefused("run " + Config("lhs", lhs) + out, {"lhs.toml", "samples"});
  std::string grid = Sweep("min = 0.0\nmax = 1.0\ncount = 200\n");
  grid += "[[sweep.params]]\nname = \"swap_margin\"\nmin = 0.0\nmax = 0.5\ncount = 200\n";
  ExpectRefused("run " + Config("grid", grid) + out, {"grid.toml", "40000 points"});
}

TEST_F(ReliabilityCli, DuplicateEntrantsAreRefusedBeforeAnyGame) {
  ExpectRefused(
      "tournament --entrants 'chaser;wall;chaser' --pairs 1 --minutes 0.05 "
      "--quiet --out " +
          P("out"),
      {"entrants 1 and 3", "same team"});
  const std::string cfg =
      Config("dup",
             "kind = \"tournament\"\npairs = 1\nminutes = 0.05\n"
             "[tournament]\nentrants = [\"wall\", \"chaser\", \"wall\"]\n");
  ExpectRefused("run " + cfg + " --quiet --out " + P("out"), {"dup.toml", "same team"});
}

TEST_F(ReliabilityCli, BadNumbersAreRefusedWhereverTheyAreGiven) {
  const std::string cfg = Config("ok",
                                 "kind = \"tournament\"\npairs = 1\nminutes = 0.05\n"
                                 "[tournament]\nentrants = [\"wall\", \"chaser\"]\n");
  const std::string out = " --quiet --out " + P("out");
  ExpectRefused("run " + cfg + " --minutes nan" + out, {"--minutes", "finite"});
  ExpectRefused("run " + cfg + " --minutes inf" + out, {"--minutes", "finite"});
  ExpectRefused(kMatch + "--seed -1 --out " + P("out"), {"--seed", "-1"});
  ExpectRefused(kMatch + "--minutes nan --out " + P("out"), {"--minutes"});
  // A config value an override replaces is checked all the same.
  const std::string pairs = Config("pairs",
                                   "kind = \"tournament\"\npairs = -1\nminutes = 0.05\n"
                                   "[tournament]\nentrants = [\"wall\", \"chaser\"]\n");
  ExpectRefused("run " + pairs + " --pairs 1" + out, {"pairs.toml", "pairs"});
  const std::string minutes =
      Config("minutes",
             "kind = \"tournament\"\npairs = 1\nminutes = \"banana\"\n"
             "[tournament]\nentrants = [\"wall\", \"chaser\"]\n");
  ExpectRefused("run " + minutes + " --minutes 0.05" + out, {"minutes.toml", "minutes"});
}

TEST_F(ReliabilityCli, OutputThatCannotBeWrittenIsAnError) {
  std::string err;
  EXPECT_EQ(RunTo("strategies", "/dev/full", &err), 1);
  EXPECT_TRUE(Contains(err, "cannot write to standard output")) << err;
  EXPECT_EQ(RunTo(kMatch + "--games 2 --json", "/dev/full", &err), 1);
  EXPECT_TRUE(Contains(err, "standard output")) << err;
  EXPECT_EQ(
      RunTo("tournament --entrants 'chaser;wall' --pairs 1 --minutes 0.05 --quiet --json "
            "--out " +
                P("t"),
            "/dev/full", &err),
      1);
  EXPECT_TRUE(Contains(err, "standard output")) << err;
  ASSERT_EQ(RunTo(kMatch + "--games 1 --replay " + P("r.pitchreplay"), "/dev/null", &err),
            0)
      << err;
  EXPECT_EQ(RunTo("replay " + P("r.pitchreplay"), "/dev/full", &err), 1);
  EXPECT_EQ(RunTo("replay " + P("r.pitchreplay") + " --jsonl -", "/dev/full", &err), 1);
  EXPECT_TRUE(Contains(err, "error")) << err;
}

// `pitchlab ARGS` with stdout a pipe whose reader closed it before the first byte (as
// `| head -1` does early) and SIGPIPE at its default action, as in a shell: the exit
// status (-SIGNAL when killed by one) and stderr.
int RunIntoClosedPipe(const std::vector<std::string>& args, const std::string& err_file,
                      std::string* err) {
  int fds[2];
  if (pipe(fds) != 0) return -1000;
  close(fds[0]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &pipe_signal);
  const std::string binary = std::string(PITCHLAB_BINARY_DIR) + "/pitchlab";
  std::vector<std::string> owned = {binary};
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(fds[1]);
  if (rc != 0) return -1001;
  int status = 0;
  waitpid(pid, &status, 0);
  *err = ReadTextFile(err_file, "stderr");
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1002;
}

TEST_F(ReliabilityCli, AClosedPipeIsAnErrorNotADeathBySignal) {
  // The README: a write error exits 1. SIGPIPE killed pitchlab instead (a shell's 141).
  std::string err;
  EXPECT_EQ(RunIntoClosedPipe({"strategies"}, P("err.txt"), &err), 1) << err;
  EXPECT_TRUE(
      Contains(err, "pitchlab: error: cannot write to standard output: Broken pipe"))
      << err;
  EXPECT_EQ(RunIntoClosedPipe({"match", "--home", "chaser", "--away", "wall", "--games",
                               "2", "--minutes", "0.05", "--quiet", "--out", P("m")},
                              P("err.txt"), &err),
            1)
      << err;
  EXPECT_TRUE(Contains(err, "Broken pipe")) << err;
  EXPECT_TRUE(fs::exists(P("m/summary.json")));  // the run's files are all written
}

TEST_F(ReliabilityCli, DevicesAreWrittenIntoNeverReplaced) {
  std::string err;
  ASSERT_EQ(RunTo(kMatch + "--games 1 --replay " + P("r.pitchreplay"), "/dev/null", &err),
            0)
      << err;
  EXPECT_EQ(RunTo("view " + P("r.pitchreplay") + " --out /dev/null", "/dev/null", &err),
            0)
      << err;
  EXPECT_EQ(
      RunTo("replay " + P("r.pitchreplay") + " --jsonl /dev/null", "/dev/null", &err), 0)
      << err;
  EXPECT_EQ(RunTo(kMatch + "--games 1 --replay /dev/null", "/dev/null", &err), 0) << err;
  struct stat st {};
  ASSERT_EQ(lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  // A link in the way of a file the user named is not written through.
  WriteFileAtomically(P("target.html"), "keep");
  fs::create_symlink(P("target.html"), P("link.html"));
  EXPECT_EQ(
      RunTo("view " + P("r.pitchreplay") + " --out " + P("link.html"), "/dev/null", &err),
      1);
  EXPECT_TRUE(Contains(err, "symbolic link")) << err;
  EXPECT_EQ(ReadTextFile(P("target.html"), "page"), "keep");
}

}  // namespace
}  // namespace pitchlab
