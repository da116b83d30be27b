// Scenario files (experiments/scripted/scenario_file.h): a good file reads as written;
// every error names FILE:LINE, the key, what was wrong and what is allowed.
#include "experiments/scripted/scenario_file.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace pitchlab {
namespace {

// Five robots of a team as TOML, robot r at (x0 - 0.1 r, 0.1 r); `extra` added to each.
std::string Robots(const std::string& team, double x0, const std::string& extra = "",
                   int count = 5) {
  std::string s;
  for (int r = 0; r < count; ++r) {
    s += "[[" + team + "]]\npos = [" + std::to_string(x0 - 0.1 * r) + ", " +
         std::to_string(0.1 * r) + "]\nheading = 0.5\n" + extra;
  }
  return s;
}

const std::string kTop = "seconds = 2.5\nkickoff = \"none\"\n[ball]\npos = [0.1, -0.2]\n";

std::string Good() {
  return "seconds = 2.5\nkickoff = \"none\"\nseed = 9\nhalf = 2\naway_spec = \"chaser\"\n"
         "[ball]\npos = [0.1, -0.2]\nvel = [0.5, 0.0]\n" +
         Robots("home", -0.3, "wheels = [0.4, -0.2]\nvel = [0.1, 0.0]\n") +
         Robots("away", 0.9);
}

// The message of ParseScenarioFile(text), "" when it reads.
std::string Error(const std::string& text) {
  try {
    ParseScenarioFile(text, "s.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ScenarioFile, AGoodFileReadsAsWritten) {
  const ScenarioFile f = ParseScenarioFile(Good(), "s.toml");
  EXPECT_EQ(f.seconds, 2.5);
  EXPECT_FALSE(f.kickoff_team.has_value());
  EXPECT_EQ(f.seed, 9u);
  EXPECT_EQ(f.half, 2);
  EXPECT_EQ(f.ball_pos, (Vec2{0.1, -0.2}));
  EXPECT_EQ(f.ball_vel, (Vec2{0.5, 0.0}));
  const ScenarioTeam& home = f.teams[kHome];
  EXPECT_TRUE(home.robots_given);
  EXPECT_EQ(home.def, nullptr);
  ASSERT_TRUE(home.robots[2].wheels.has_value());
  EXPECT_EQ(home.robots[2].wheels->left, 0.4);
  EXPECT_EQ(home.robots[2].wheels->right, -0.2);
  EXPECT_NEAR(home.robots[2].pos.x, -0.5, 1e-12);
  EXPECT_EQ(home.robots[2].heading, 0.5);
  EXPECT_EQ(home.robots[2].vel, (Vec2{0.1, 0.0}));
  const ScenarioTeam& away = f.teams[kAway];
  EXPECT_EQ(away.spec, "chaser");
  ASSERT_NE(away.def, nullptr);
  EXPECT_FALSE(away.robots[0].wheels.has_value());
  // A kick-off needs no poses; the defaults stand.
  const ScenarioFile k = ParseScenarioFile("seconds = 1\nkickoff = \"away\"\n", "k.toml");
  EXPECT_EQ(k.kickoff_team, kAway);
  EXPECT_EQ(k.seed, 1u);
  EXPECT_EQ(k.half, 1);
  EXPECT_FALSE(k.teams[kHome].robots_given);
}

TEST(ScenarioFile, WrongRobotCountNamesTheTableAndTheCount) {
  const std::string e = Error(kTop + Robots("home", -0.3, "", 4) + Robots("away", 0.9));
  EXPECT_TRUE(Has(e, "s.toml:")) << e;
  EXPECT_TRUE(Has(e, "key 'home'")) << e;
  EXPECT_TRUE(Has(e, "exactly 5 robots")) << e;
  EXPECT_TRUE(Has(e, "got 4")) << e;
}

TEST(ScenarioFile, BadKickoffListsTheAllowedValues) {
  const std::string e = Error("seconds = 1\nkickoff = \"hom\"\n");
  EXPECT_TRUE(Has(e, "s.toml:2:")) << e;
  EXPECT_TRUE(Has(e, "key 'kickoff'")) << e;
  EXPECT_TRUE(Has(e, "none")) << e;
  EXPECT_TRUE(Has(e, "home")) << e;
  EXPECT_TRUE(Has(e, "away")) << e;
  EXPECT_TRUE(Has(e, "'hom'")) << e;
  EXPECT_TRUE(Has(Error("seconds = 1\n"), "missing required key 'kickoff'"));
}

TEST(ScenarioFile, MissingPosNamesTheRobot) {
  std::string text = kTop + Robots("home", -0.3) + Robots("away", 0.9);
  // Robot 3 of away loses its pos.
  std::size_t at = 0;
  for (int k = 0; k < 9; ++k) at = text.find("[[", at + 1);
  const std::size_t pos = text.find("pos = ", at);
  text.erase(pos, text.find('\n', pos) - pos + 1);
  const std::string e = Error(text);
  EXPECT_TRUE(Has(e, "s.toml:")) << e;
  EXPECT_TRUE(Has(e, "missing required key 'away[3].pos'")) << e;
  EXPECT_TRUE(Has(Error("seconds = 1\nkickoff = \"none\"\n"), "missing [ball]"));
  EXPECT_TRUE(Has(Error(kTop + Robots("home", -0.3)), "missing [[away]]"));
}

TEST(ScenarioFile, SomeWheelsAndNoSpecIsAnError) {
  std::string home = Robots("home", -0.3);
  home.insert(home.find("heading"), "wheels = [0.5, 0.5]\n");  // robot 0 only
  const std::string e = Error(kTop + home + Robots("away", 0.9));
  EXPECT_TRUE(Has(e, "s.toml:")) << e;
  EXPECT_TRUE(Has(e, "home[1].wheels")) << e;
  EXPECT_TRUE(Has(e, "home_spec")) << e;
  EXPECT_TRUE(Has(e, "allowed:")) << e;
  // With a spec for the others it reads; a spec that drives nobody does not.
  EXPECT_EQ(Error("home_spec = \"idle\"\n" + kTop + home + Robots("away", 0.9)), "");
  const std::string all =
      Error("home_spec = \"idle\"\n" + kTop + Robots("home", -0.3, "wheels = [0, 0]\n") +
            Robots("away", 0.9));
  EXPECT_TRUE(Has(all, "key 'home_spec'") && Has(all, "drives no robot")) << all;
}

TEST(ScenarioFile, ValuesOutOfRangeSayWhatIsAllowed) {
  const std::string robots = Robots("home", -0.3) + Robots("away", 0.9);
  auto with = [&](const std::string& top) {
    return Error(top + "[ball]\npos = [0.1, -0.2]\n" + robots);
  };
  std::string e = with("seconds = 0\nkickoff = \"none\"\n");
  EXPECT_TRUE(Has(e, "s.toml:1:") && Has(e, "'seconds'") && Has(e, "> 0")) << e;
  e = with("seconds = 1\nkickoff = \"none\"\nhalf = 3\n");
  EXPECT_TRUE(Has(e, "'half'") && Has(e, "[1, 2]")) << e;
  e = with("seconds = 1\nkickoff = \"none\"\nhome_spec = \"nosuch\"\n");
  EXPECT_TRUE(Has(e, "'home_spec'") && Has(e, "nosuch")) << e;
  e = with("seconds = 1\nkickoff = \"none\"\nsecs = 2\n");
  EXPECT_TRUE(Has(e, "unknown key 'secs'") && Has(e, "seconds")) << e;
  e = Error("seconds = 1\nkickoff = \"none\"\n[ball]\npos = [3.0, 0.0]\n" + robots);
  EXPECT_TRUE(Has(e, "s.toml:4:") && Has(e, "'ball.pos'") && Has(e, "off the field"))
      << e;
  // Behind an end wall beside the goal: off the field; inside the goal box: allowed.
  e = Error("seconds = 1\nkickoff = \"none\"\n[ball]\npos = [1.2, 0.8]\n" + robots);
  EXPECT_TRUE(Has(e, "'ball.pos'") && Has(e, "off the field")) << e;
  e = Error("seconds = 1\nkickoff = \"none\"\n[ball]\npos = [1.2, 0.1]\n" + robots);
  EXPECT_FALSE(Has(e, "off the field")) << e;
  e = Error("seconds = 1\nkickoff = \"none\"\n[ball]\npos = [0.0]\n" + robots);
  EXPECT_TRUE(Has(e, "'ball.pos'") && Has(e, "2 numbers")) << e;
  e = Error(kTop + Robots("home", -0.3, "wheels = [5.0, 0.0]\n") + Robots("away", 0.9));
  EXPECT_TRUE(Has(e, "'home[0].wheels'") && Has(e, "[-2.9, 2.9]")) << e;
  e = Error("seconds = [\n");
  EXPECT_TRUE(Has(e, "s.toml:") && Has(e, "invalid TOML")) << e;
}

TEST(ScenarioFile, EveryCommittedExampleReads) {
  for (const char* name :
       {"keeper_push", "keeper_push_goal", "wall_pin", "stalemate", "physics/step",
        "physics/turn", "physics/roll", "physics/head_on_2.9", "physics/head_on_1.0",
        "physics/wall_bounce"}) {
    const std::string path =
        std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/" + name + ".toml";
    EXPECT_NO_THROW(ReadScenarioFile(path)) << path;
  }
}

}  // namespace
}  // namespace pitchlab
