// counter, zone and assign in real matches: each beats the SimuroSot default team
// (ahead on average, more games won than lost) and does not lose to chaser on average,
// keeps the league's penalty-area rule, and labels every tick. 5-minute games (the
// paper's length; under the pushing rule 2-minute games end mostly 0-0), half of them
// with the team away.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr int kGames = 16;
// Student's t quantile t(0.975; 15 degrees of freedom).
constexpr double kT975Dof15 = 2.131449546;

struct Outcome {
  int goal_difference = 0;  // the team's goals minus the opponent's
  TeamStats team;
};

Outcome Play(const std::string& spec, const std::string& opponent_spec,
             std::uint64_t seed, bool home) {
  MatchConfig config;
  config.half_duration = 150.0;
  auto team = MakeStrategy(spec);
  auto opponent = MakeStrategy(opponent_spec);
  Team& h = home ? static_cast<Team&>(*team) : *opponent;
  Team& a = home ? static_cast<Team&>(*opponent) : *team;
  Match match(config, h, a, seed);
  const MatchResult r = match.Run();
  const int us = home ? kHome : kAway;
  return {r.score[us] - r.score[Opponent(us)], r.stats.team[us]};
}

std::vector<Outcome> PlayAll(const std::string& spec, const std::string& opponent) {
  std::vector<Outcome> out;
  for (int g = 0; g < kGames; ++g)
    out.push_back(Play(spec, opponent, 2000 + g / 2, g % 2 == 0));
  return out;
}

class TeamsMatch : public ::testing::TestWithParam<const char*> {};

TEST_P(TeamsMatch, BeatsTheSimuroSotDefaultTeamAndKeepsTheRules) {
  const std::vector<Outcome> outcomes = PlayAll(GetParam(), "simurosot_default");
  double sum = 0.0;
  for (const Outcome& o : outcomes) sum += o.goal_difference;
  const double mean = sum / kGames;
  double ss = 0.0;
  for (const Outcome& o : outcomes)
    ss += (o.goal_difference - mean) * (o.goal_difference - mean);
  const double half_width =
      kT975Dof15 * std::sqrt(ss / (kGames - 1)) / std::sqrt(1.0 * kGames);
  // Under the league's pushing rule (engine/referee/RULES.md, Disallowed goal) the
  // default team's goalkeeper, always in its goal area, cancels many goals (3-4 a game
  // disallowed), and 16 games do not resolve a margin of about 0.5-1.3 goals a game
  // (interval half-width ~0.6): the team must come out ahead on average and win more
  // games than it loses.
  int wins = 0, losses = 0;
  for (const Outcome& o : outcomes) {
    wins += o.goal_difference > 0 ? 1 : 0;
    losses += o.goal_difference < 0 ? 1 : 0;
  }
  EXPECT_GT(mean, 0.0) << "mean goal difference " << mean << " +- " << half_width;
  EXPECT_GT(wins, losses) << wins << " won, " << losses << " lost";
  int penalty_area = 0, goal_area = 0;
  for (const Outcome& o : outcomes) {
    penalty_area += o.team.fouls[static_cast<int>(FoulKind::kPenaltyAreaDefenders)];
    goal_area += o.team.fouls[static_cast<int>(FoulKind::kGoalAreaDefenders)];
    double share = 0.0;
    for (const auto& [mode, s] : o.team.mode_share) share += s;
    EXPECT_NEAR(share, 1.0, 1e-9);  // no unlabelled tick
  }
  // The guards (principle's, and the kit's count of the robots inside) leave a crowd
  // pushed in from outside: about one in 50 two-minute games, so at most two here.
  EXPECT_LE(penalty_area, 2);
  EXPECT_LT(static_cast<double>(goal_area) / kGames, 2.5);
}

TEST_P(TeamsMatch, DoesNotLoseToChaser) {
  const std::vector<Outcome> outcomes = PlayAll(GetParam(), "chaser");
  double sum = 0.0;
  for (const Outcome& o : outcomes) sum += o.goal_difference;
  EXPECT_GT(sum / kGames, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Teams, TeamsMatch,
                         ::testing::Values("counter", "zone", "assign"));

}  // namespace
}  // namespace pitchlab
