// The official referee's rules on scripted positions (experiments/scenarios/fira/, each
// file under referee.profile = "fira"): each gives the official call, its control (one
// line of the file changed) gives none, and the laws profile's call on the same file is
// the one its comments state -- the two referees side by side.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/text_file.h"
#include "engine/replay_calls.h"
#include "experiments/scripted/scenario_run.h"

namespace pitchlab {
namespace {

struct Expected {
  CallRule rule = CallRule::kNone;  // kNone: no call at all
  RestartKind restart = RestartKind::kNone;
  int restart_team = -1;
  std::int64_t tick = 0;  // 0: any tick
};

struct OfficialRule {
  std::string file;      // in experiments/scenarios/fira/
  Expected fira;         // the official call
  std::string from, to;  // the control: this text of the file replaced
  Expected laws;         // the same file under the laws
};

const std::vector<OfficialRule>& Rules() {
  static const std::vector<OfficialRule> rules = {
      {"goal",
       {CallRule::kGoal, RestartKind::kKickOff, kAway, 0},
       "pos = [0.8, 0.0]\nvel = [1.5, 0.0]",
       "pos = [0.8, 0.45]\nvel = [1.5, 0.0]",
       {CallRule::kGoal, RestartKind::kKickOff, kAway, 0}},
      {"penalty_area_defenders",
       {CallRule::kPenaltyAreaDefenders, RestartKind::kPenaltyKick, kAway, 1},
       "[ball]\npos = [-0.5, -0.5]",
       "[ball]\npos = [0.5, -0.5]",
       {CallRule::kPenaltyAreaDefenders, RestartKind::kPenaltyKick, kAway, 20}},
      {"goal_area_defenders",
       {CallRule::kGoalAreaDefenders, RestartKind::kPenaltyKick, kAway, 1},
       "pos = [-1.05, -0.1]",
       "pos = [-0.94, -0.1]",
       {CallRule::kGoalAreaDefenders, RestartKind::kPenaltyKick, kAway, 1}},
      {"goalkeeper_contact",
       {CallRule::kGoalkeeperContact, RestartKind::kGoalKick, kAway, 0},
       "[ball]\npos = [0.85, 0.2]",
       "[ball]\npos = [0.6, 0.2]",
       {CallRule::kGoalkeeperCharge, RestartKind::kGoalKick, kAway, 0}},
      {"penalty_area_attackers",
       {CallRule::kPenaltyAreaAttackers, RestartKind::kGoalKick, kAway, 1},
       "pos = [0.8, -0.3]",
       "pos = [0.6, -0.3]",
       {}},
      {"stalemate",
       {CallRule::kStalemate, RestartKind::kFreeBall, -1, 600},
       "seconds = 10.5",
       "seconds = 9.9",
       {CallRule::kStalemate, RestartKind::kGoalKick, kHome, 600}},
  };
  return rules;
}

std::string Path(const std::string& name) {
  return std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/fira/" + name +
         ".toml";
}

std::vector<CallEntry> Calls(const std::string& text, const std::string& path,
                             const std::vector<std::string>& flags) {
  return CallsOf(RunScenario(ParseScenarioFile(text, path, flags)).replay);
}

void Check(const std::vector<CallEntry>& calls, const Expected& e,
           const std::string& what) {
  if (e.rule == CallRule::kNone) {
    EXPECT_TRUE(calls.empty()) << what << ": " << calls.size() << " call(s), first rule "
                               << CallRuleName(calls.front().rule);
    return;
  }
  ASSERT_FALSE(calls.empty()) << what;
  const CallEntry& c = calls.front();
  EXPECT_EQ(CallRuleName(c.rule), std::string(CallRuleName(e.rule))) << what;
  EXPECT_EQ(c.restart, e.restart) << what;
  EXPECT_EQ(c.restart_team, e.restart_team) << what;
  if (e.tick != 0) {
    EXPECT_EQ(c.tick, e.tick) << what;
  }
}

TEST(FiraScenarios, EachOfficialRuleGivesTheOfficialCallAndItsControlNone) {
  for (const OfficialRule& r : Rules()) {
    const std::string path = Path(r.file);
    const std::string text = ReadTextFile(path, "scenario file", 1 << 20);
    Check(Calls(text, path, {}), r.fira, r.file + " (fira)");
    const std::size_t at = text.find(r.from);
    ASSERT_NE(at, std::string::npos) << r.file << ": '" << r.from << "' not in the file";
    std::string control = text;
    control.replace(at, r.from.size(), r.to);
    Check(Calls(control, path, {}), Expected{}, r.file + " (fira, control)");
    Check(Calls(text, path, {"referee.profile=laws"}), r.laws, r.file + " (laws)");
  }
}

TEST(FiraScenarios, AGoalkeeperContactIsCalledOnTheFirstTouchTheLawsTenTicksLater) {
  const std::string path = Path("goalkeeper_contact");
  const std::string text = ReadTextFile(path, "scenario file", 1 << 20);
  const std::vector<CallEntry> fira = Calls(text, path, {});
  const std::vector<CallEntry> laws = Calls(text, path, {"referee.profile=laws"});
  ASSERT_FALSE(fira.empty());
  ASSERT_FALSE(laws.empty());
  EXPECT_EQ(laws.front().tick - fira.front().tick, 10);
}

}  // namespace
}  // namespace pitchlab
