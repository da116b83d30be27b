// `simurosot(lib=...)`: loading SimuroSot libraries (in a child process and in-process),
// the Environment they are given, the wheel mapping, Create/Destroy across resets,
// private copies, the content hash in the spec, and clear reasons for broken libraries
// (whole matches: simurosot_match_test.cc; crashes, hangs and the like:
// simurosot_isolation_test.cc).
//
// The test libraries are built with the system compiler into a scratch directory (the
// tests skip when there is none); the sample team's library comes from
// PITCHLAB_SAMPLE_TEAM_SO (tests skip when it is not set).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "engine/match.h"
#include "strategies/core/registry.h"
#include "strategies/foreign/simurosot/simurosot_team.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

using simurosot::FieldSide;

// Old-style C++ strategy (windows.h names, extern "C" __declspec(dllexport)) that
// writes known wheel commands and reports what it saw, and its own globals, through
// them. Its Destroy appends a line to $PITCHLAB_PROBE_LOG, so a test can see it called
// in either isolation mode.
constexpr const char* kProbeSource = R"(
#include <cstdio>
#include <cstdlib>
#include "strategies/foreign/simurosot/sdk/windows.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

struct ProbeData { long ticks; long serial; };
static long g_creates = 0;  // per copy of the library

BOOL APIENTRY DllMain(HANDLE hModule, DWORD ul_reason_for_call, LPVOID lpReserved) {
  return TRUE;
}

extern "C" __declspec(dllexport) void Create(Environment* env) {
  env->userData = new ProbeData{0, ++g_creates};
}

extern "C" __declspec(dllexport) void Destroy(Environment* env) {
  ProbeData* d = static_cast<ProbeData*>(env->userData);
  if (const char* log = std::getenv("PITCHLAB_PROBE_LOG")) {
    if (FILE* f = std::fopen(log, "a")) {
      std::fprintf(f, "destroy %ld %ld\n", d->serial, d->ticks);
      std::fclose(f);
    }
  }
  delete d;
  env->userData = 0;
}

extern "C" __declspec(dllexport) void Strategy(Environment* env) {
  ProbeData* d = static_cast<ProbeData*>(env->userData);
  ++d->ticks;
  env->home[0].velocityLeft = 125;
  env->home[0].velocityRight = -125;
  env->home[1].velocityLeft = 500;
  env->home[1].velocityRight = -62.5;
  env->home[3].velocityLeft = d->ticks;
  env->home[3].velocityRight = d->serial;
  if (d->ticks == 1) env->home[4].velocityLeft = 50;  // then left alone
  env->predictedBall.pos.z = 7;
}
)";

// A C library without Strategy.
constexpr const char* kNoStrategySource = R"(
#include "strategies/foreign/simurosot/sdk/windows.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"
__declspec(dllexport) void Create(Environment* env) { env->userData = 0; }
__declspec(dllexport) void Destroy(Environment* env) { env->userData = 0; }
)";

// Runs every probe test in both isolation modes.
class ProbeLibraryTest : public ::testing::TestWithParam<const char*> {
 protected:
  static void SetUpTestSuite() {
    if (!testing::HaveCompiler("c++")) return;
    dir_ = new std::filesystem::path(testing::ScratchDir("probe"));
    path_ = new std::string(testing::BuildLibrary(*dir_, "probe", kProbeSource, "c++"));
  }
  static void TearDownTestSuite() {
    if (dir_ != nullptr) std::filesystem::remove_all(*dir_);
    delete dir_;
    delete path_;
    dir_ = nullptr;
    path_ = nullptr;
  }
  void SetUp() override {
    if (path_ == nullptr)
      GTEST_SKIP() << "no C++ compiler (c++) to build the probe library";
    ASSERT_FALSE(path_->empty())
        << "building the probe library failed; see " << (*dir_ / "probe.log");
    log_ = (*dir_ / (std::string("destroy_") + GetParam() + ".log")).string();
    std::filesystem::remove(log_);
    setenv("PITCHLAB_PROBE_LOG", log_.c_str(), 1);
  }
  void TearDown() override { unsetenv("PITCHLAB_PROBE_LOG"); }

  std::unique_ptr<SimuroSotTeam> Make(const std::string& args = "") {
    std::unique_ptr<Strategy> s = MakeStrategy("simurosot(lib=\"" + *path_ +
                                               "\",isolate=" + GetParam() + args + ")");
    auto* team = dynamic_cast<SimuroSotTeam*>(s.get());
    EXPECT_NE(team, nullptr);
    s.release();
    return std::unique_ptr<SimuroSotTeam>(team);
  }
  std::string DestroyLog() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  static std::filesystem::path* dir_;
  static std::string* path_;
  std::string log_;
};
std::filesystem::path* ProbeLibraryTest::dir_ = nullptr;
std::string* ProbeLibraryTest::path_ = nullptr;

INSTANTIATE_TEST_SUITE_P(Isolation, ProbeLibraryTest,
                         ::testing::Values("process", "none"));

TEST_P(ProbeLibraryTest, EachResetStartsAFreshCopyAndTheEndCallsDestroy) {
  {
    auto team = Make();
    team->Reset(7);
    const TeamView v = testing::ParkedView();
    team->Decide(v);
    team->Decide(v);
    const TeamCommand c3 = team->Decide(v);
    // userData kept between calls: three ticks counted since Create.
    EXPECT_DOUBLE_EQ(c3.wheels[3].left, simurosot::WheelSpeed(3, v.max_wheel_speed));
    team->Reset(7);  // a reset really resets: Destroy, then a fresh copy and Create
    EXPECT_EQ(DestroyLog(), "destroy 1 3\n");
    const TeamCommand c1 = team->Decide(v);
    EXPECT_DOUBLE_EQ(c1.wheels[3].left, simurosot::WheelSpeed(1, v.max_wheel_speed));
    // The fresh copy's globals are fresh too: its first Create.
    EXPECT_DOUBLE_EQ(c1.wheels[3].right, simurosot::WheelSpeed(1, v.max_wheel_speed));
  }
  EXPECT_EQ(DestroyLog(), "destroy 1 3\ndestroy 1 1\n");  // the destructor's Destroy
}

TEST_P(ProbeLibraryTest, WheelCommandsMapOntoTheTopSpeedClamped) {
  auto team = Make();
  team->Reset(1);
  TeamView v = testing::ParkedView();
  v.max_wheel_speed = 2.5;
  const TeamCommand c = team->Decide(v);
  EXPECT_DOUBLE_EQ(c.wheels[0].left, 2.5);
  EXPECT_DOUBLE_EQ(c.wheels[0].right, -2.5);
  EXPECT_DOUBLE_EQ(c.wheels[1].left, 2.5);  // 500 clamped to 125
  EXPECT_DOUBLE_EQ(c.wheels[1].right, -1.25);
  EXPECT_DOUBLE_EQ(c.wheels[2].left, 0.0);  // never written: 0 from Create's Environment
  EXPECT_DOUBLE_EQ(c.wheels[4].left, 1.0);  // 50 units
  // The next tick the library leaves robot 4 alone: it keeps its last command, as in
  // the simulator.
  const TeamCommand c2 = team->Decide(v);
  EXPECT_DOUBLE_EQ(c2.wheels[4].left, 1.0);
  EXPECT_EQ(c.mode, kNoLabel);
  EXPECT_EQ(c.roles[0], kNoLabel);
}

TEST_P(ProbeLibraryTest, TheEnvironmentIsTheWorldInInchesForTheChosenSide) {
  MatchConfig config;
  WorldState world;
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      world.robots[t][r].pos = {-0.9 + 0.4 * r, t == 0 ? -0.3 : 0.5};
      world.robots[t][r].heading = 0.3 * r - t;
    }
  }
  world.ball.pos = {0.2, -0.1};
  world.game_state = GameState::kFreeKick;
  world.restart_team = kAway;
  for (const char* side : {"left", "right"}) {
    SCOPED_TRACE(side);
    auto team = Make(std::string(",side=") + side + ",colour=yellow");
    team->Reset(1);
    const FieldSide fs =
        std::string(side) == "left" ? FieldSide::kLeft : FieldSide::kRight;
    TeamView v = Match::MakeView(config, world, kHome);
    team->Decide(v);
    const Environment& env = team->environment();
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const Vector3D h = simurosot::ToInches(v.us[r].pos, fs);
      EXPECT_DOUBLE_EQ(env.home[r].pos.x, h.x);
      EXPECT_DOUBLE_EQ(env.home[r].pos.y, h.y);
      EXPECT_DOUBLE_EQ(env.home[r].rotation, simurosot::ToDegrees(v.us[r].heading, fs));
      const Vector3D o = simurosot::ToInches(v.them[r].pos, fs);
      EXPECT_DOUBLE_EQ(env.opponent[r].pos.x, o.x);
      EXPECT_DOUBLE_EQ(env.opponent[r].rotation,
                       simurosot::ToDegrees(v.them[r].heading, fs));
    }
    // Home team in the first half: the view is the world, so side=left is absolute.
    if (fs == FieldSide::kLeft) {
      EXPECT_NEAR(env.currentBall.pos.x, 6.8118 + (0.2 + 1.1) / 0.0254, 1e-9);
      EXPECT_NEAR(env.currentBall.pos.y, 6.3730 + (-0.1 + 0.9) / 0.0254, 1e-9);
    }
    // First tick: lastBall is the ball itself.
    EXPECT_DOUBLE_EQ(env.lastBall.pos.x, env.currentBall.pos.x);
    EXPECT_EQ(env.fieldBounds.left, 6);
    EXPECT_EQ(env.fieldBounds.right, 93);
    EXPECT_EQ(env.fieldBounds.top, 77);
    EXPECT_EQ(env.fieldBounds.bottom, 6);
    EXPECT_EQ(env.goalBounds.left, 2);
    EXPECT_EQ(env.goalBounds.right, 97);
    EXPECT_EQ(env.goalBounds.top, 49);
    EXPECT_EQ(env.goalBounds.bottom, 33);
    EXPECT_EQ(env.gameState, SIMUROSOT_FREE_KICK);
    EXPECT_EQ(env.whosBall,
              SIMUROSOT_BLUE_BALL);  // the away team's restart; we are yellow
    EXPECT_NE(env.userData, nullptr);
    EXPECT_DOUBLE_EQ(env.predictedBall.pos.z, 7);  // what the library wrote

    // Next tick: the ball moved; lastBall is the previous ball and predictedBall is
    // refilled with the one-step prediction.
    const Vector3D before = env.currentBall.pos;
    void* user_data = env.userData;
    world.ball.pos += Vec2{0.03, 0.01};
    v = Match::MakeView(config, world, kHome);
    team->Decide(v);
    EXPECT_DOUBLE_EQ(env.lastBall.pos.x, before.x);
    EXPECT_DOUBLE_EQ(env.lastBall.pos.y, before.y);
    EXPECT_NEAR(env.predictedBall.pos.x, 2 * env.currentBall.pos.x - before.x, 1e-9);
    EXPECT_EQ(env.userData, user_data);
    world.ball.pos -= Vec2{0.03, 0.01};
  }
}

TEST_P(ProbeLibraryTest, HomeAndAwaySidesFollowTheHalves) {
  MatchConfig config;
  WorldState world;
  world.ball.pos = {0.4, 0.3};
  for (int half : {0, 1}) {
    world.half = half;
    for (int team_index : {kHome, kAway}) {
      auto team = Make(team_index == kHome ? ",side=home" : ",side=away");
      team->Reset(1);
      team->Decide(Match::MakeView(config, world, team_index));
      // Playing the side it is told, the library sees the true world frame.
      EXPECT_NEAR(team->environment().currentBall.pos.x, 6.8118 + (0.4 + 1.1) / 0.0254,
                  1e-9)
          << "half " << half << " team " << team_index;
      EXPECT_NEAR(team->environment().currentBall.pos.y, 6.3730 + (0.3 + 0.9) / 0.0254,
                  1e-9);
    }
  }
}

TEST_P(ProbeLibraryTest, TeamsFromOneFileHaveCopiesOfTheirOwn) {
  auto a = Make();
  auto b = Make();
  a->Reset(1);
  b->Reset(1);
  const TeamView v = testing::ParkedView();
  a->Decide(v);
  a->Decide(v);
  const TeamCommand cb = b->Decide(v);
  // b's ticks and its copy's Create count are its own, whatever a did.
  EXPECT_DOUBLE_EQ(cb.wheels[3].left, simurosot::WheelSpeed(1, v.max_wheel_speed));
  EXPECT_DOUBLE_EQ(cb.wheels[3].right, simurosot::WheelSpeed(1, v.max_wheel_speed));
}

TEST_P(ProbeLibraryTest, TheSpecCarriesTheLibrarysContentHash) {
  const StrategyDef def =
      ResolveStrategy("simurosot(lib=\"" + *path_ + "\",isolate=" + GetParam() + ")");
  const std::string hash = def.values.GetString("lib_hash");
  EXPECT_EQ(hash.rfind("fnv1a64:", 0), 0u) << hash;
  EXPECT_EQ(hash.size(), 8u + 16u);
  EXPECT_NE(def.resolved.find("lib_hash=" + hash), std::string::npos) << def.resolved;
  EXPECT_EQ(def.canonical.find("lib_hash"), std::string::npos) << def.canonical;
  // The resolved text reads back (the hash matches the file)...
  EXPECT_EQ(ResolveStrategy(def.resolved).resolved, def.resolved);
  // ...and a pinned hash that the file does not have is refused, naming the file.
  try {
    ResolveStrategy("simurosot(lib=\"" + *path_ +
                    "\",lib_hash=fnv1a64:0000000000000000)");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(*path_), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has changed"), std::string::npos) << e.what();
  }
}

TEST(SimuroSotLoaderErrorTest, AMissingLibraryIsAClearError) {
  try {
    MakeStrategy("simurosot(lib=/nonexistent/dir/team.so)");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/team.so"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos)
        << e.what();
  }
  try {
    MakeStrategy("simurosot");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lib=PATH"), std::string::npos) << e.what();
  }
}

// What Reset of `spec` throws: the TeamFailure's message ("" if it does not fail).
std::string ResetFailure(const std::string& spec) {
  std::unique_ptr<Strategy> team = MakeStrategy(spec);
  try {
    team->Reset(1);
  } catch (const TeamFailure& e) {
    return e.what();
  }
  return "";
}

// A library that cannot be played is no error of the run: the team forfeits its games
// (in a match, at tick 0), with a reason naming the file and the problem.
TEST(SimuroSotLoaderErrorTest, ALibraryWithoutStrategyFailsAtResetNamingIt) {
  if (!testing::HaveCompiler("cc")) GTEST_SKIP() << "no C compiler (cc)";
  const auto dir = testing::ScratchDir("no_strategy");
  const std::string lib = testing::BuildLibrary(dir, "broken", kNoStrategySource, "cc");
  ASSERT_FALSE(lib.empty()) << "building the test library failed; see " << dir;
  for (const char* isolate : {"process", "none"}) {
    const std::string what =
        ResetFailure("simurosot(lib=\"" + lib + "\",isolate=" + isolate + ")");
    EXPECT_NE(what.find("'Strategy'"), std::string::npos) << isolate << ": " << what;
    EXPECT_NE(what.find(lib), std::string::npos) << isolate << ": " << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(SimuroSotLoaderErrorTest, AFileThatIsNoLibraryFailsAtResetNamingIt) {
  const auto dir = testing::ScratchDir("not_a_library");
  const std::string path = (dir / "team.so").string();
  std::ofstream(path) << "not an ELF file\n";
  for (const char* isolate : {"process", "none"}) {
    const std::string what =
        ResetFailure("simurosot(lib=\"" + path + "\",isolate=" + isolate + ")");
    EXPECT_NE(what.find(path), std::string::npos) << isolate << ": " << what;
    EXPECT_NE(what.find("dlopen"), std::string::npos) << isolate << ": " << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(SimuroSotLoaderErrorTest, BadSideOrColourIsAClearError) {
  const std::string sample = testing::SampleTeamLibrary();
  if (sample.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  EXPECT_THROW(MakeStrategy("simurosot(lib=\"" + sample + "\",side=up)"),
               std::invalid_argument);
  EXPECT_THROW(MakeStrategy("simurosot(lib=\"" + sample + "\",colour=red)"),
               std::invalid_argument);
  EXPECT_THROW(MakeStrategy("simurosot(lib=\"" + sample + "\",isolate=docker)"),
               std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
