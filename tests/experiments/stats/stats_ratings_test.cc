// Maximum-likelihood ratings (ratings.h).
//
// Published reference: the Bradley-Terry fit of Agresti, Categorical Data Analysis (2nd
// ed., 2002), section 10.6, Table 10.11, as reproduced by the R package BradleyTerry2
// (hturner/BradleyTerry2: its data/baseball.csv and the package's own test of that
// table): 1987 American League East, 7 teams, Baltimore the reference; the other six
// abilities (natural-log odds units) sorted are 0.68, 1.11, 1.25, 1.29, 1.44, 1.58, and
// every standard error rounds to 0.3. No draws in baseball, so our draw-as-half-win model
// is exactly that Bradley-Terry model on the Elo scale (Elo = ability * 400 / ln 10).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/rng.h"
#include "experiments/stats/elo.h"
#include "experiments/stats/ratings.h"

namespace pitchlab::stats {
namespace {

constexpr double kEloPerNat = 400.0 / std::numbers::ln10;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FitRatings, ReproducesAgrestisBaseballTable) {
  const std::vector<std::string> teams = {
      "Milwaukee", "Detroit", "Toronto", "New York", "Boston", "Cleveland", "Baltimore"};
  const auto id = [&](const char* name) {
    return static_cast<int>(std::find(teams.begin(), teams.end(), name) - teams.begin());
  };
  struct Row {
    const char* home;
    const char* away;
    int home_wins;
    int away_wins;
  };
  // BradleyTerry2 data/baseball.csv.
  const Row rows[] = {{"Milwaukee", "Detroit", 4, 3},   {"Milwaukee", "Toronto", 4, 2},
                      {"Milwaukee", "New York", 4, 3},  {"Milwaukee", "Boston", 6, 1},
                      {"Milwaukee", "Cleveland", 4, 2}, {"Milwaukee", "Baltimore", 6, 0},
                      {"Detroit", "Milwaukee", 3, 3},   {"Detroit", "Toronto", 4, 2},
                      {"Detroit", "New York", 4, 3},    {"Detroit", "Boston", 6, 0},
                      {"Detroit", "Cleveland", 6, 1},   {"Detroit", "Baltimore", 4, 3},
                      {"Toronto", "Milwaukee", 2, 5},   {"Toronto", "Detroit", 4, 3},
                      {"Toronto", "New York", 2, 4},    {"Toronto", "Boston", 4, 3},
                      {"Toronto", "Cleveland", 4, 2},   {"Toronto", "Baltimore", 6, 0},
                      {"New York", "Milwaukee", 3, 3},  {"New York", "Detroit", 5, 1},
                      {"New York", "Toronto", 2, 5},    {"New York", "Boston", 4, 3},
                      {"New York", "Cleveland", 4, 2},  {"New York", "Baltimore", 6, 1},
                      {"Boston", "Milwaukee", 5, 1},    {"Boston", "Detroit", 2, 5},
                      {"Boston", "Toronto", 3, 3},      {"Boston", "New York", 4, 2},
                      {"Boston", "Cleveland", 5, 2},    {"Boston", "Baltimore", 6, 0},
                      {"Cleveland", "Milwaukee", 2, 5}, {"Cleveland", "Detroit", 3, 3},
                      {"Cleveland", "Toronto", 3, 4},   {"Cleveland", "New York", 4, 3},
                      {"Cleveland", "Boston", 4, 2},    {"Cleveland", "Baltimore", 2, 4},
                      {"Baltimore", "Milwaukee", 2, 5}, {"Baltimore", "Detroit", 1, 5},
                      {"Baltimore", "Toronto", 1, 6},   {"Baltimore", "New York", 2, 4},
                      {"Baltimore", "Boston", 1, 6},    {"Baltimore", "Cleveland", 3, 4}};
  std::vector<Encounter> encounters;
  for (const Row& r : rows) {
    encounters.push_back({.i = id(r.home),
                          .j = id(r.away),
                          .wins_i = r.home_wins,
                          .draws = 0,
                          .losses_i = r.away_wins});
  }
  const RatingsResult fit = FitRatings(teams, encounters, "Baltimore");
  EXPECT_EQ(fit.anchor, 6);
  EXPECT_EQ(fit.ratings[6].elo, 0.0);
  EXPECT_EQ(fit.ratings[6].elo_stderr, 0.0);
  std::vector<double> abilities;
  for (int k = 0; k < 6; ++k) {
    abilities.push_back(fit.ratings[k].elo / kEloPerNat);
    // "standard errors are about 0.3" (rounded to one decimal).
    EXPECT_NEAR(fit.ratings[k].elo_stderr / kEloPerNat, 0.3, 0.05) << teams[k];
  }
  std::sort(abilities.begin(), abilities.end());
  const double table[] = {0.68, 1.11, 1.25, 1.29, 1.44, 1.58};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(abilities[k], table[k], 0.005) << k;
  // Each team played 13 games against each of 6 others.
  for (const EntrantRating& r : fit.ratings) EXPECT_EQ(r.games, 78);
}

TEST(FitRatings, TwoEntrantsGiveTheScoreBasedElo) {
  // With one encounter the MLE solves E = score, so it is ScoreToElo(score), and the
  // information n s (1 - s) gives the standard error.
  const std::vector<std::string> names = {"a", "b"};
  const std::vector<Encounter> e = {
      {.i = 0, .j = 1, .wins_i = 30, .draws = 14, .losses_i = 16}};
  const RatingsResult fit = FitRatings(names, e, "b");
  const double s = (30.0 + 7.0) / 60.0;
  EXPECT_NEAR(fit.ratings[0].elo, ScoreToElo(s), 1e-9);
  EXPECT_NEAR(fit.ratings[0].elo_stderr, kEloPerNat / std::sqrt(60.0 * s * (1.0 - s)),
              1e-9);
  EXPECT_NEAR(fit.ratings[0].elo_ci95.hi - fit.ratings[0].elo,
              kZ95 * fit.ratings[0].elo_stderr, 1e-9);
  EXPECT_EQ(fit.ratings[1].elo, 0.0);
  EXPECT_DOUBLE_EQ(fit.ratings[0].points, 37.0);
  EXPECT_DOUBLE_EQ(fit.ratings[1].points, 23.0);
  // Anchoring on the other side negates it.
  const RatingsResult other = FitRatings(names, e, "a");
  EXPECT_NEAR(other.ratings[1].elo, -fit.ratings[0].elo, 1e-9);
  EXPECT_NEAR(other.ratings[1].elo_stderr, fit.ratings[0].elo_stderr, 1e-9);
}

// A small round-robin with draws, in both orders of every encounter.
std::vector<Encounter> SampleRoundRobin() {
  return {{.i = 0, .j = 1, .wins_i = 12, .draws = 6, .losses_i = 2},
          {.i = 2, .j = 0, .wins_i = 3, .draws = 5, .losses_i = 12},
          {.i = 0, .j = 3, .wins_i = 9, .draws = 4, .losses_i = 7},
          {.i = 1, .j = 2, .wins_i = 8, .draws = 8, .losses_i = 4},
          {.i = 3, .j = 1, .wins_i = 10, .draws = 6, .losses_i = 4},
          {.i = 2, .j = 3, .wins_i = 2, .draws = 7, .losses_i = 11}};
}

TEST(FitRatings, ExpectedPointsEqualActualPointsAtTheFit) {
  // Ordo's defining property: the ML equations say each entrant's expected points over
  // its games equal its actual points.
  const std::vector<std::string> names = {"p", "q", "r", "s"};
  const std::vector<Encounter> encounters = SampleRoundRobin();
  const RatingsResult fit = FitRatings(names, encounters, "q");
  std::vector<double> expected(4, 0.0);
  for (const Encounter& e : encounters) {
    const double games = static_cast<double>(e.wins_i + e.draws + e.losses_i);
    const double ei = EloToScore(fit.ratings[e.i].elo - fit.ratings[e.j].elo);
    expected[e.i] += games * ei;
    expected[e.j] += games * (1.0 - ei);
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(expected[k], fit.ratings[k].points, 1e-8) << names[k];
  }
  EXPECT_LT(fit.iterations, 15);
}

TEST(FitRatings, AnchorOnlyShiftsTheScale) {
  const std::vector<std::string> names = {"p", "q", "r", "s"};
  const std::vector<Encounter> encounters = SampleRoundRobin();
  const RatingsResult by_q = FitRatings(names, encounters, "q");
  const RatingsResult by_s = FitRatings(names, encounters, "s");
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(by_s.ratings[k].elo, by_q.ratings[k].elo - by_q.ratings[3].elo, 1e-8);
  }
  // The variance of a difference is anchor-free: Var(p - r) from either covariance.
  const auto var_diff = [](const RatingsResult& f, int a, int b) {
    return f.covariance[a][a] + f.covariance[b][b] - 2.0 * f.covariance[a][b];
  };
  EXPECT_NEAR(var_diff(by_q, 0, 2), var_diff(by_s, 0, 2), 1e-8);
  EXPECT_NEAR(by_s.ratings[1].elo_stderr * by_s.ratings[1].elo_stderr,
              var_diff(by_q, 1, 3), 1e-8);
}

TEST(FitRatings, EncounterOrientationDoesNotMatter) {
  const std::vector<std::string> names = {"p", "q", "r", "s"};
  std::vector<Encounter> flipped;
  for (const Encounter& e : SampleRoundRobin()) {
    flipped.push_back({.i = e.j,
                       .j = e.i,
                       .wins_i = e.losses_i,
                       .draws = e.draws,
                       .losses_i = e.wins_i});
  }
  const RatingsResult a = FitRatings(names, SampleRoundRobin(), "p");
  const RatingsResult b = FitRatings(names, flipped, "p");
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.ratings[k].elo, b.ratings[k].elo, 1e-9);
    EXPECT_NEAR(a.ratings[k].elo_stderr, b.ratings[k].elo_stderr, 1e-9);
  }
}

TEST(FitRatings, RecoversTheRatingsThatGeneratedTheGames) {
  // Entrants with known Elo; 300 games per encounter with a 20% draw rate drawn from the
  // model. The fit must land within three standard errors of the truth for everyone.
  const std::vector<double> truth = {0.0, 120.0, -90.0, 210.0, 40.0};
  const std::vector<std::string> names = {"anchor", "b", "c", "d", "e"};
  Rng rng(SeedFor(7, 4));
  std::vector<Encounter> encounters;
  for (int i = 0; i < 5; ++i) {
    for (int j = i + 1; j < 5; ++j) {
      const double e = EloToScore(truth[i] - truth[j]);
      constexpr double kDraw = 0.2;
      Encounter enc{.i = i, .j = j};
      for (int g = 0; g < 300; ++g) {
        const double u = rng.Uniform();
        if (u < e - 0.5 * kDraw) {
          ++enc.wins_i;
        } else if (u < e + 0.5 * kDraw) {
          ++enc.draws;
        } else {
          ++enc.losses_i;
        }
      }
      encounters.push_back(enc);
    }
  }
  const RatingsResult fit = FitRatings(names, encounters, "anchor");
  for (int k = 1; k < 5; ++k) {
    const EntrantRating& r = fit.ratings[k];
    EXPECT_LT(std::fabs(r.elo - truth[k]), 3.0 * r.elo_stderr) << names[k];
    EXPECT_GT(r.elo_stderr, 10.0);
    EXPECT_LT(r.elo_stderr, 40.0);
  }
}

TEST(FitRatings, PerfectScoresHaveNoFiniteMaximumUnlessRegularised) {
  const std::vector<std::string> names = {"strong", "mid", "idle"};
  const std::vector<Encounter> encounters = {
      {.i = 0, .j = 1, .wins_i = 10, .draws = 0, .losses_i = 0},
      {.i = 0, .j = 2, .wins_i = 10, .draws = 0, .losses_i = 0},
      {.i = 1, .j = 2, .wins_i = 6, .draws = 2, .losses_i = 2}};
  const std::string won = MessageOf([&] { FitRatings(names, encounters, "mid"); });
  EXPECT_NE(won.find("no other entrant scored a point against strong"), std::string::npos)
      << won;
  // Seen from the anchor on the winning side, the others lost everything.
  const std::string lost = MessageOf([&] { FitRatings(names, encounters, "strong"); });
  EXPECT_NE(lost.find("mid, idle scored no point"), std::string::npos) << lost;

  const RatingsResult fit =
      FitRatings(names, encounters, "mid", RatingOptions{.prior_draws = 1.0});
  EXPECT_TRUE(std::isfinite(fit.ratings[0].elo));
  EXPECT_GT(fit.ratings[0].elo, 200.0);
  EXPECT_LT(fit.ratings[2].elo, 0.0);
  // The prior is not counted as played games.
  EXPECT_EQ(fit.ratings[0].games, 20);
  EXPECT_DOUBLE_EQ(fit.ratings[0].points, 20.0);
}

TEST(FitRatings, RejectsBadInputWithClearMessages) {
  const std::vector<std::string> names = {"a", "b", "c"};
  const std::vector<Encounter> ok = {
      {.i = 0, .j = 1, .wins_i = 2, .draws = 1, .losses_i = 1}};
  EXPECT_NE(MessageOf([&] { FitRatings(names, ok, "a"); }).find("c have no chain"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { FitRatings(names, ok, "z"); }).find("anchor 'z'"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              FitRatings(names, std::vector<Encounter>{{.i = 0, .j = 3}}, "a");
            }).find("encounters[0]: entrant index out of range"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              FitRatings(names, std::vector<Encounter>{{.i = 1, .j = 1, .wins_i = 1}},
                         "a");
            }).find("cannot meet itself"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              FitRatings(names, std::vector<Encounter>{{.i = 0, .j = 1, .draws = -2}},
                         "a");
            }).find("negative count"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              FitRatings({"a", "a"}, ok, "a");
            }).find("appears twice"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { FitRatings({"a"}, {}, "a"); }).find("at least 2"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              FitRatings({"a", "b"}, ok, "a", RatingOptions{.prior_draws = -1});
            }).find("prior_draws"),
            std::string::npos);
}

}  // namespace
}  // namespace pitchlab::stats
