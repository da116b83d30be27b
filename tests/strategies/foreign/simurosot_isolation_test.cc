// Libraries that fail, in whole matches: each failure -- a crash, abort(), exit(), a
// stack overflow, an endless loop, a slow call, a C++ exception, a NaN command, a
// missing entry point, a file that is no library, too much memory -- ends the match
// as a forfeit of that team with its reason and tick, and nothing else; a library with
// global state plays the same game whoever else uses its file, in both isolation
// modes; each team works in a scratch folder of its own; a host whose pitchlab is
// killed ends. The test teams are
// tests/strategies/foreign/libs/test_team.c (tests/CMakeLists.txt builds them).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "engine/match.h"
#include "strategies/core/registry.h"
#include "strategies/foreign/scratch_dir.h"
#include "tests/strategies/foreign/simurosot_test_util.h"
#include "tests/strategies/foreign/test_team_libs.h"

extern char** environ;

namespace pitchlab {
namespace {

using testing::Spec;
using testing::TeamLib;

MatchResult Play(const std::string& home, const std::string& away, std::uint64_t seed = 3,
                 double half_duration = 2.0) {
  MatchConfig config;
  config.half_duration = half_duration;
  const std::unique_ptr<Strategy> h = MakeStrategy(home);
  const std::unique_ptr<Strategy> a = MakeStrategy(away);
  Match match(config, *h, *a, seed);
  return match.Run();
}

struct FailureCase {
  const char* team;    // test team name
  const char* args;    // extra spec arguments
  std::int64_t tick;   // expected forfeit tick
  const char* reason;  // expected in the reason
};

void PrintTo(const FailureCase& c, std::ostream* os) { *os << c.team << c.args; }

class FailingLibraryTest : public ::testing::TestWithParam<FailureCase> {};

TEST_P(FailingLibraryTest, TheMatchEndsAsAForfeitWithItsReasonAndTick) {
  const FailureCase& c = GetParam();
  for (const bool away : {false, true}) {
    SCOPED_TRACE(away ? "away" : "home");
    const std::string bad = Spec(TeamLib(c.team), c.args);
    const MatchResult r = away ? Play("idle", bad) : Play(bad, "idle");
    ASSERT_TRUE(r.forfeit.has_value());
    EXPECT_EQ(r.forfeit->team, away ? kAway : kHome);
    EXPECT_EQ(r.forfeit->tick, c.tick);
    EXPECT_EQ(r.ticks, c.tick);  // no tick is played after it
    EXPECT_NE(r.forfeit->reason.find(c.reason), std::string::npos) << r.forfeit->reason;
  }
}

// Call 30 (test_team.c's TEAM_FAULT_CALL) is made at decision tick 29.
INSTANTIATE_TEST_SUITE_P(
    InAChildProcess, FailingLibraryTest,
    ::testing::Values(
        FailureCase{"segfault", "", 29, "Strategy: killed by signal SIGSEGV"},
        FailureCase{"segfault_create", "", 0, "Create: killed by signal SIGSEGV"},
        // The crash comes while pitchlab sleeps on the futex: the socket's hang-up
        // ends the wait (a futex cannot tell), long before the time limit.
        FailureCase{"slow_segfault", ",call_timeout=20", 29,
                    "Strategy: killed by signal SIGSEGV"},
        FailureCase{"abort", "", 29, "Strategy: killed by signal SIGABRT"},
        FailureCase{"exit", "", 29,
                    "Strategy: the library ended its process (exit code 3)"},
        FailureCase{"stack", "", 29, "Strategy: killed by signal SIGSEGV"},
        FailureCase{"loop", ",call_timeout=0.2", 29, "Strategy: no answer within 0.2 s"},
        FailureCase{"slow", ",call_timeout=0.25", 29,
                    "Strategy: no answer within 0.25 s"},
        FailureCase{"throw", "", 29,
                    "Strategy threw an exception of type 'int' (not a std::exception)"},
        FailureCase{"nan", "", 29,
                    "Strategy wrote a wheel command that is not a finite number "
                    "(home[2].velocityRight = nan, call 30)"},
        FailureCase{"no_strategy", "", 0, "has no symbol 'Strategy'"},
        FailureCase{"not_a_library", "", 0, "cannot load the library"}),
    [](const auto& info) { return std::string(info.param.team); });

// In-process, what can be caught is caught the same way (a crash would end the test).
INSTANTIATE_TEST_SUITE_P(
    InProcess, FailingLibraryTest,
    ::testing::Values(
        FailureCase{"throw", ",isolate=none", 29,
                    "Strategy threw an exception of type 'int' (not a std::exception)"},
        FailureCase{"nan", ",isolate=none", 29, "(home[2].velocityRight = nan, call 30)"},
        FailureCase{"no_strategy", ",isolate=none", 0, "has no symbol 'Strategy'"},
        FailureCase{"not_a_library", ",isolate=none", 0, "cannot load the library"}),
    [](const auto& info) { return std::string(info.param.team); });

TEST(SimuroSotIsolationTest, OverItsMemoryLimitALibraryCrashesAlone) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "no address-space limit under AddressSanitizer (team_host_main.cc)";
#endif
  const MatchResult r = Play(Spec(TeamLib("hog"), ",memory_limit=64"), "idle");
  ASSERT_TRUE(r.forfeit.has_value());
  EXPECT_EQ(r.forfeit->tick, 29);
  EXPECT_NE(r.forfeit->reason.find("SIGSEGV"), std::string::npos) << r.forfeit->reason;
  // With room enough it plays the whole match.
  EXPECT_FALSE(Play(Spec(TeamLib("hog"), ",memory_limit=2048"), "idle").forfeit);
}

// The host's pid: the pitchlab-team-host whose parent is `parent` (-1 while none).
pid_t HostOf(pid_t parent) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    std::ifstream in(entry.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    // "PID (COMM) STATE PPID ...": COMM may hold spaces and parentheses.
    const std::size_t open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string comm = stat.substr(open + 1, close - open - 1);
    std::istringstream rest(stat.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && comm.rfind("pitchlab-team", 0) == 0) return std::stoi(name);
  }
  return -1;
}

// pitchlab killed (SIGKILL: no destructor closes anything) while its team's library
// loops inside a call: the host sees its parent gone and ends, leaving nothing behind.
TEST(SimuroSotIsolationTest, AHostEndsWhenPitchlabIsKilled) {
  // Orphans come to this process, so that the host can be collected here.
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  std::vector<std::string> args{PITCHLAB_BINARY_DIR "/pitchlab",
                                "match",
                                "--home",
                                Spec(TeamLib("loop"), ",call_timeout=600"),
                                "--away",
                                "idle",
                                "--minutes",
                                "1",
                                "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pitchlab = -1;
  ASSERT_EQ(posix_spawn(&pitchlab, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // The game's host, once the one that described the library (when the spec was
  // resolved) is gone; soon past call 30 its library loops.
  pid_t host = -1;
  for (int i = 0; i < 2000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const pid_t now = HostOf(pitchlab);
    if (now > 0 && now == host && i >= 50) break;
    host = now;
  }
  kill(pitchlab, SIGKILL);
  int status = 0;
  waitpid(pitchlab, &status, 0);
  ASSERT_GT(host, 0) << "no pitchlab-team-host appeared";
  bool ended = false;
  for (int i = 0; i < 1000 && !ended; ++i) {
    ended = waitpid(host, &status, WNOHANG) == host;
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!ended) {
    kill(-host, SIGKILL);
    waitpid(host, &status, 0);
  }
  prctl(PR_SET_CHILD_SUBREAPER, 0);
  EXPECT_TRUE(ended) << "the host still ran 10 s after pitchlab was killed";
}

TEST(SimuroSotIsolationTest, ACrashInDestroyAfterTheGameChangesNothing) {
  const MatchResult r = Play(Spec(TeamLib("destroy_fclose_null")), "idle");
  EXPECT_FALSE(r.forfeit.has_value());
  EXPECT_EQ(r.ticks, 2 * 120);
  EXPECT_EQ(r.hash, Play(Spec(TeamLib("plain")), "idle").hash);  // the same play
}

// Cut short, a library fails to load (its headers are missing), or loads with code
// pages beyond the end of the file, which crash with SIGBUS when touched (the case of
// a half-copied .so). Either way it is that team's forfeit at tick 0.
TEST(SimuroSotIsolationTest, ATruncatedLibraryForfeitsAtTickZero) {
  const auto dir = testing::ScratchDir("truncated");
  const std::string cut = (dir / "team_cut.so").string();
  const std::uintmax_t size = std::filesystem::file_size(TeamLib("plain"));
  for (const std::uintmax_t keep : {std::uintmax_t{64}, size / 2}) {
    SCOPED_TRACE(keep);
    std::filesystem::copy_file(TeamLib("plain"), cut,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, keep);
    const MatchResult r = Play("idle", Spec(cut));
    ASSERT_TRUE(r.forfeit.has_value());
    EXPECT_EQ(r.forfeit->team, kAway);
    EXPECT_EQ(r.forfeit->tick, 0);
    const std::string& why = r.forfeit->reason;
    EXPECT_TRUE(why.find("cannot load the library '" + cut + "'") != std::string::npos ||
                why.find("Create: killed by signal SIGBUS") != std::string::npos)
        << why;
  }
  std::filesystem::remove_all(dir);
}

TEST(SimuroSotIsolationTest, EachTeamWritesItsFilesInAFolderOfItsOwnRemovedAfterwards) {
  const auto root = testing::ScratchDir("scratch_root");
  const std::string previous = SetScratchRoot(root.string());
  // Both teams write "c:\strategy\team.txt" (one file name on Linux) with their pid and
  // check it every call: sharing a folder, one would read the other's and forfeit.
  const std::string files = Spec(TeamLib("files"));
  MatchResult r1, r2;
  std::thread t([&] { r2 = Play(files, files, 4); });
  r1 = Play(files, files, 3);
  t.join();
  SetScratchRoot(previous);
  EXPECT_FALSE(r1.forfeit.has_value()) << r1.forfeit->reason;
  EXPECT_FALSE(r2.forfeit.has_value()) << r2.forfeit->reason;
  EXPECT_FALSE(std::filesystem::exists("c:\\strategy\\team.txt"));
  EXPECT_TRUE(std::filesystem::is_empty(root)) << "scratch folders left behind";
  std::filesystem::remove_all(root);
}

// The global-state team reads counters that every team of one copy would share.
class GlobalStateTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GlobalStateTest, ALibraryWithGlobalsPlaysTheSameGameWhoeverSharesItsFile) {
  const std::string args = std::string(",isolate=") + GetParam();
  const std::string global = Spec(TeamLib("global"), args);
  // Another file with the same bytes: independent by construction.
  const auto dir = testing::ScratchDir(std::string("global_copy_") + GetParam());
  const std::string copy = (dir / "team_global_copy.so").string();
  std::filesystem::copy_file(TeamLib("global"), copy);
  const std::uint64_t reference = Play(global, Spec(copy, args)).hash;
  // The same file on both sides, and two such matches at once on two threads.
  EXPECT_EQ(Play(global, global).hash, reference);
  std::uint64_t h1 = 0, h2 = 0;
  std::thread t([&] { h2 = Play(global, global).hash; });
  h1 = Play(global, global).hash;
  t.join();
  EXPECT_EQ(h1, reference);
  EXPECT_EQ(h2, reference);
  // And the two isolation modes play the same game.
  EXPECT_EQ(Play(Spec(TeamLib("global"), ",isolate=process"),
                 Spec(TeamLib("global"), ",isolate=none"))
                .hash,
            reference);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Isolation, GlobalStateTest,
                         ::testing::Values("process", "none"));

}  // namespace
}  // namespace pitchlab
