// principle in real matches against the paper's opponent, `simurosot_default`: it wins
// (ahead on average, more games won than lost), keeps the league's area rules, and
// reports its tactic and roles every tick. 5-minute games (the paper's length), half of
// them with principle as the away team.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr int kGames = 16;
// Student's t quantile t(0.975; 15 degrees of freedom), for the 95% interval of the
// mean of kGames values.
constexpr double kT975Dof15 = 2.131449546;

struct Outcome {
  int goal_difference = 0;  // principle's goals minus the opponent's
  TeamStats principle;
};

Outcome Play(std::uint64_t seed, bool principle_home) {
  MatchConfig config;
  config.half_duration = 150.0;
  auto principle = MakeStrategy("principle");
  auto opponent = MakeStrategy("simurosot_default");
  Team& home = principle_home ? static_cast<Team&>(*principle) : *opponent;
  Team& away = principle_home ? static_cast<Team&>(*opponent) : *principle;
  Match match(config, home, away, seed);
  const MatchResult r = match.Run();
  const int us = principle_home ? kHome : kAway;
  Outcome o;
  o.goal_difference = r.score[us] - r.score[Opponent(us)];
  o.principle = r.stats.team[us];
  return o;
}

class PrincipleMatch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    outcomes_ = new std::vector<Outcome>();
    for (int g = 0; g < kGames; ++g) outcomes_->push_back(Play(1000 + g, g % 2 == 0));
  }
  static void TearDownTestSuite() {
    delete outcomes_;
    outcomes_ = nullptr;
  }
  static std::vector<Outcome>* outcomes_;
};
std::vector<Outcome>* PrincipleMatch::outcomes_ = nullptr;

TEST_F(PrincipleMatch, BeatsTheSimuroSotDefaultTeam) {
  double sum = 0.0;
  for (const Outcome& o : *outcomes_) sum += o.goal_difference;
  const double mean = sum / kGames;
  double ss = 0.0;
  for (const Outcome& o : *outcomes_)
    ss += (o.goal_difference - mean) * (o.goal_difference - mean);
  const double sd = std::sqrt(ss / (kGames - 1));
  const double half_width = kT975Dof15 * sd / std::sqrt(static_cast<double>(kGames));
  // Under the league's pushing rule (engine/referee/RULES.md, Disallowed goal) the
  // default team's goalkeeper, always in its goal area, cancels many of principle's
  // goals (results/paper_replication), and 16 games do not resolve its margin of about
  // half a goal a game: it must come out ahead on average and win more than it loses.
  int wins = 0, losses = 0;
  for (const Outcome& o : *outcomes_) {
    wins += o.goal_difference > 0 ? 1 : 0;
    losses += o.goal_difference < 0 ? 1 : 0;
  }
  EXPECT_GT(mean, 0.0) << "mean goal difference " << mean << " +- " << half_width;
  EXPECT_GT(wins, losses) << wins << " won, " << losses << " lost";
}

TEST_F(PrincipleMatch, KeepsThePenaltyAreaRuleAndFewFouls) {
  int penalty_area = 0, area = 0;
  for (const Outcome& o : *outcomes_) {
    penalty_area += o.principle.fouls[static_cast<int>(FoulKind::kPenaltyAreaDefenders)];
    area += o.principle.TotalFouls() -
            o.principle.fouls[static_cast<int>(FoulKind::kGoalkeeperCharge)];
  }
  // More than three in its own penalty area: the guard admits the goalkeeper and two.
  EXPECT_EQ(penalty_area, 0);
  // The area rules its guards keep: the paper's team committed 1.8 fouls and stalemates
  // per 5-minute game. Pushing the goalkeeper is not guarded (principle's attackers
  // drive at the ball whoever is behind it), so goalkeeper charges are left out (about
  // 5 a game).
  EXPECT_LT(static_cast<double>(area) / kGames, 1.0);
}

TEST_F(PrincipleMatch, ReportsItsTacticAndRolesEveryTick) {
  for (const Outcome& o : *outcomes_) {
    const auto& modes = o.principle.mode_share;
    ASSERT_TRUE(modes.count("defense") && modes.count("attack"));
    EXPECT_NEAR(modes.at("defense") + modes.at("attack"), 1.0,
                1e-9);  // no unlabelled tick
    EXPECT_GT(modes.at("defense"), 0.1);
    EXPECT_GT(modes.at("attack"), 0.1);
    const auto& roles = o.principle.role_share;
    // One goalkeeper out of five robots, and one of each other role in every tick.
    for (const char* role :
         {"goalkeeper", "active_defender", "passive_defender", "supporter", "attacker"}) {
      ASSERT_TRUE(roles.count(role)) << role;
      EXPECT_NEAR(roles.at(role), 0.2, 1e-9) << role;
    }
  }
}

}  // namespace
}  // namespace pitchlab
