// `pitchlab scenario` (cli/scenario_command.cc): scripted situations
// give the calls the rules say, deterministically; --json has the documented fields;
// --replay writes a replay that `pitchlab replay` lists with the calls' rules.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "base/text_file.h"
#include "engine/replay_calls.h"
#include "experiments/scripted/scenario_run.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

using testing::Contains;
using testing::FreshTestDir;
using testing::RunPitchlab;
using testing::WriteConfig;

std::string Example(const std::string& name) {
  return std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/" + name + ".toml";
}

// Everyone idle, parked off the ball's path; the ball rolls into the away goal.
const char* kEmptyGoal = R"(seconds = 1.0
kickoff = "none"
[ball]
pos = [0.85, 0.0]
vel = [1.5, 0.0]
[[home]]
pos = [-1.0, 0.0]
heading = 0.0
[[home]]
pos = [-0.3, 0.5]
heading = 0.0
[[home]]
pos = [-0.3, -0.5]
heading = 0.0
[[home]]
pos = [-0.5, 0.2]
heading = 0.0
[[home]]
pos = [-0.5, -0.2]
heading = 0.0
[[away]]
pos = [0.6, 0.6]
heading = 3.1416
[[away]]
pos = [0.3, 0.5]
heading = 3.1416
[[away]]
pos = [0.3, -0.5]
heading = 3.1416
[[away]]
pos = [0.5, -0.6]
heading = 3.1416
[[away]]
pos = [0.2, 0.0]
heading = 3.1416
)";

TEST(Scenario, ABallIntoAnEmptyGoalIsOneGoalAndAKickOffForTheConceder) {
  const ScenarioOutcome out = RunScenario(ParseScenarioFile(kEmptyGoal, "goal.toml"));
  const std::vector<CallEntry> calls = CallsOf(out.replay);
  ASSERT_EQ(calls.size(), 1u) << (calls.empty() ? "" : CallText(calls[1]));
  const CallEntry& c = calls[0];
  EXPECT_EQ(c.kind, CallKind::kGoal);
  EXPECT_EQ(c.team, kHome);
  EXPECT_EQ(c.rule, CallRule::kGoal);
  EXPECT_FALSE(c.own_goal);
  EXPECT_EQ(c.restart, RestartKind::kKickOff);
  EXPECT_EQ(c.restart_team, kAway);
  EXPECT_EQ(c.score_after, (std::array<int, kTeams>{1, 0}));
  EXPECT_EQ(out.result.score, (std::array<int, kTeams>{1, 0}));
  EXPECT_EQ(out.replay.ticks.size(), 60u);
  EXPECT_EQ(out.replay.ticks.front().tick, 1);
}

TEST(Scenario, ABallPinnedByHeldWheelsIsAWallPinFreeBallNotAStalemate) {
  const ScenarioOutcome out = RunScenario(ReadScenarioFile(Example("wall_pin")));
  const std::vector<CallEntry> calls = CallsOf(out.replay);
  ASSERT_GE(calls.size(), 1u);
  const CallEntry& c = calls[0];
  EXPECT_EQ(c.kind, CallKind::kFreeBall) << CallText(c);
  EXPECT_EQ(c.rule, CallRule::kWallPin) << CallText(c);
  EXPECT_EQ(c.restart, RestartKind::kFreeBall);
  EXPECT_EQ(c.restart_team, -1);
  EXPECT_GT(c.called_at.y, 0.8);  // called against the top wall...
  // ...and restarted on that quarter's free-ball spot, 0.3 m off the side wall.
  EXPECT_EQ(c.spot, FreeBallSpot(FieldGeometry{}, c.called_at));
  EXPECT_NEAR(c.spot.y, 0.6, 1e-12);
  EXPECT_TRUE(Contains(CallText(c), "rule wall_pin")) << CallText(c);
}

TEST(Scenario, AStillBallIsAStalemateFreeBall) {
  const ScenarioOutcome out = RunScenario(ReadScenarioFile(Example("stalemate")));
  const std::vector<CallEntry> calls = CallsOf(out.replay);
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].kind, CallKind::kFreeBall);
  EXPECT_EQ(calls[0].rule, CallRule::kStalemate);
  EXPECT_NEAR(calls[0].called_at.x, -0.3, 1e-9);
  EXPECT_NEAR(calls[0].called_at.y, 0.4, 1e-9);
  // The restart's spot is where the ball is placed: the quarter's free-ball spot...
  EXPECT_NEAR(calls[0].spot.x, -0.55, 1e-12);
  EXPECT_NEAR(calls[0].spot.y, 0.6, 1e-12);
  // ...which the replay's next tick shows the ball at (placed at rest, untouched).
  const TickRecord& next = out.replay.ticks.at(static_cast<std::size_t>(calls[0].tick));
  EXPECT_NEAR(next.ball.x, -0.55, 1e-4);
  EXPECT_NEAR(next.ball.y, 0.6, 1e-4);
}

TEST(Scenario, AKickOffForTheTeamTheFileNames) {
  const ScenarioFile f =
      ParseScenarioFile("seconds = 0.5\nkickoff = \"away\"\nhalf = 2\n", "k.toml");
  const ScenarioOutcome out = RunScenario(f);
  ASSERT_FALSE(out.replay.ticks.empty());
  const TickRecord& first = out.replay.ticks.front();
  EXPECT_EQ(first.half, 1);
  EXPECT_EQ(first.game_state, GameState::kPlaceKick);  // idle teams: nobody touches it
  EXPECT_EQ(first.tick, MatchConfig{}.TicksPerHalf() + 1);
}

TEST(Scenario, SameFileSameOutcome) {
  const ScenarioFile f = ReadScenarioFile(Example("keeper_push"));
  const ScenarioOutcome a = RunScenario(f);
  const ScenarioOutcome b = RunScenario(f);
  EXPECT_EQ(a.result.hash, b.result.hash);
  EXPECT_EQ(a.replay.ticks, b.replay.ticks);
}

// The league's example: keeper and ball rammed into the goal. The keeper touched the
// ball last, yet the goal is the attackers', disallowed for their push.
TEST(ScenarioCommand, AGoalRammedInThroughTheGoalkeeperIsDisallowed) {
  const auto r = RunPitchlab("scenario " + Example("keeper_push_goal") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("calls").size(), 1u) << r.out;
  const auto& c = j["calls"][0];
  EXPECT_EQ(c["kind"], "disallowed_goal");
  EXPECT_EQ(c["team"], 0);
  EXPECT_EQ(c["foul"], "goalkeeper_charge");
  EXPECT_EQ(c["restart"], "goal_kick");
  EXPECT_EQ(c["restart_team"], 1);
  EXPECT_EQ(c["own_goal"], false);
  EXPECT_EQ(c["disallowed"], true);
  EXPECT_EQ(j["score"], nlohmann::json::array({0, 0}));
}

TEST(ScenarioCommand, JsonHasTheCallsScoreAndStats) {
  const auto r = RunPitchlab("scenario " + Example("wall_pin") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.at("calls").is_array());
  ASSERT_GE(j["calls"].size(), 1u);
  const auto& c = j["calls"][0];
  for (const char* key :
       {"tick", "time", "kind", "team", "foul", "rule", "restart", "restart_team", "spot",
        "called_at", "score", "own_goal", "disallowed"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_EQ(c["kind"], "free_ball");
  EXPECT_EQ(c["rule"], "wall_pin");
  EXPECT_EQ(c["restart"], "free_ball");
  EXPECT_EQ(c["restart_team"], -1);
  EXPECT_EQ(c["spot"].size(), 2u);
  EXPECT_EQ(c["called_at"].size(), 2u);
  EXPECT_NEAR(c["spot"][1].get<double>(), 0.6, 1e-12);  // the placement, not the call
  EXPECT_GT(c["called_at"][1].get<double>(), 0.8);
  EXPECT_EQ(j.at("score").size(), 2u);
  for (const char* side : {"home", "away"}) {
    for (const char* key :
         {"goals", "own_goals", "disallowed_goals", "fouls", "stalemates"}) {
      EXPECT_TRUE(j.at("stats").at(side).contains(key)) << side << " " << key;
    }
  }
  EXPECT_EQ(j.at("hash").get<std::string>().size(), 16u);
  // Deterministic: the same file prints the same bytes.
  EXPECT_EQ(RunPitchlab("scenario " + Example("wall_pin") + " --json").out, r.out);
}

TEST(ScenarioCommand, ReplayOfTheScenarioListsTheCallsWithTheirRules) {
  const auto dir = FreshTestDir("scenario_command");
  const std::string file = (dir / "pin.pitchreplay").string();
  const auto s = RunPitchlab("scenario " + Example("wall_pin") + " --replay " + file);
  ASSERT_EQ(s.exit_code, 0) << s.out;
  EXPECT_TRUE(Contains(s.out, "rule wall_pin")) << s.out;
  EXPECT_TRUE(Contains(s.out, "restart free_ball for nobody at (")) << s.out;
  const auto r = RunPitchlab("replay " + file);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "free_ball  team -  rule wall_pin")) << r.out;
  EXPECT_TRUE(Contains(r.out, "score 0-0")) << r.out;
  const auto e = RunPitchlab("replay " + file + " --jsonl -");
  ASSERT_EQ(e.exit_code, 0);
  std::istringstream lines(e.out);
  std::string line;
  int with_rule = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j.contains("call")) {
      EXPECT_TRUE(j.contains("rule") && j.contains("restart") &&
                  j.contains("restart_team") && j.contains("own_goal"))
          << line;
      with_rule += j["rule"] == "wall_pin" ? 1 : 0;
    }
  }
  EXPECT_GE(with_rule, 1);
  // The viewer reads it too.
  const auto v = RunPitchlab("view " + file + " --out " + (dir / "pin.html").string());
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "pin.html"));
}

TEST(ScenarioCommand, ABadFileFailsNamingFileLineAndKey) {
  const auto dir = FreshTestDir("scenario_command");
  const std::string path =
      WriteConfig(dir, "bad", "seconds = 1.0\nkickoff = \"sideways\"\n");
  const auto r = RunPitchlab("scenario " + path, true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.out, path + ":2:")) << r.out;
  EXPECT_TRUE(Contains(r.out, "kickoff")) << r.out;
  EXPECT_TRUE(Contains(r.out, "none")) << r.out;
}

// A scenario plays under its file's [match] table and the --match flags over it; the
// conditions off their defaults are printed, and a default scenario's output is what it
// always was (no "conditions").
TEST(ScenarioCommand, PlaysUnderTheFilesMatchTableAndTheMatchFlags) {
  const auto dir = FreshTestDir("scenario_command_match");
  const auto json = [](const std::string& args) {
    const auto r = RunPitchlab("scenario " + args + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return nlohmann::json::parse(r.out);
  };
  const auto plain = json(Example("keeper_push"));
  EXPECT_FALSE(plain.contains("conditions"));
  const auto flagged = json(Example("keeper_push") + " --match physics=firasim");
  EXPECT_EQ(flagged.at("conditions"), nlohmann::json({{"physics", "firasim"}}));
  EXPECT_NE(flagged["hash"], plain["hash"]);  // other robots, another game

  // The same conditions from the file's [match] table.
  std::string text = ReadTextFile(Example("keeper_push"), "scenario file", 1 << 20);
  const std::string with_table =
      WriteConfig(dir, "firasim", text + "\n[match]\nphysics = \"firasim\"\n");
  EXPECT_EQ(json(with_table)["hash"], flagged["hash"]);
  // The flag over the table: back to the default physics, the default game.
  const auto back = json(with_table + " --match physics=simurosot_2005");
  EXPECT_FALSE(back.contains("conditions"));
  EXPECT_EQ(back["hash"], plain["hash"]);
  // The text output names them.
  EXPECT_TRUE(Contains(RunPitchlab("scenario " + with_table).out,
                       "match conditions: physics=firasim"));

  // A bad condition in the table names the file, line and the allowed presets.
  const std::string bad =
      WriteConfig(dir, "bad_physics", text + "\n[match]\nphysics = \"firasm\"\n");
  const auto r = RunPitchlab("scenario " + bad, true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.out, bad + ":")) << r.out;
  EXPECT_TRUE(Contains(r.out, "simurosot_2005, firasim")) << r.out;
}

TEST(ScenarioCommand, PrintsTheMeasuresOfTheFileUnderTheGivenPhysics) {
  // experiments/scenarios/physics/step.toml: the step response of docs/physics.md.
  const std::string step =
      std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/physics/step.toml";
  const auto r = RunPitchlab("scenario " + step + " --match physics=firasim");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "2 measure(s)")) << r.out;
  EXPECT_TRUE(Contains(r.out, "top_speed            2.9 m/s")) << r.out;
  const auto j = nlohmann::json::parse(
      RunPitchlab("scenario " + step + " --match physics=firasim --json").out);
  ASSERT_EQ(j.at("measures").size(), 2u);
  EXPECT_EQ(j["measures"][1]["name"], "time_to_63pct_speed");
  EXPECT_EQ(j["measures"][1]["unit"], "s");
  const double firasim = j["measures"][1]["value"].get<double>();
  EXPECT_NEAR(firasim, 1.44, 0.144);  // FIRASim's ramp, within 10%
  // The default physics: the first-order motor's 0.28 s.
  const auto d = nlohmann::json::parse(RunPitchlab("scenario " + step + " --json").out);
  EXPECT_NEAR(d["measures"][1]["value"].get<double>(), 0.28, 0.028);
  // A scenario without measures has no "measures" field.
  EXPECT_FALSE(nlohmann::json::parse(
                   RunPitchlab("scenario " + Example("keeper_push") + " --json").out)
                   .contains("measures"));
}

}  // namespace
}  // namespace pitchlab
