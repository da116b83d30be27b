// The objective of a tuning run: a strategy spec's result in side-swapped pairs of games
// against weighted opponents on a given seed set, and the game player that feeds those
// games from the run's stream (resume) or plays them on the batch runner.
//
// Seeds. A "seed set" is one 64-bit number S; pair p against opponent e (1..M) is played
// with game seed SeedFor(S, PairIndex(0, e, p)) (job.h; both games of a pair share it,
// sides swapped), exactly the seeds of a one-candidate gauntlet Schedule(entrants,
// Gauntlet(1 + M, 1), pairs, S). Every subject played on the same S meets the same seeds:
// that is how all candidates of one Ask batch get common random numbers. Seed sets come
// from separate streams of the run seed (search generation g, re-evaluation round r,
// validation), so re-evaluation and validation seeds are fresh. An opponent may be given
// a stable opponent index i other than its place (a hall of fame's champions, tune.h):
// its pairs then have the seeds SeedFor(S, PairIndex(0, i + 1, p)) = PairSeed(S, p, i),
// whatever the other opponents are.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/match_config.h"
#include "experiments/run/game_run.h"
#include "experiments/run/job.h"

namespace pitchlab {

enum class TuneObjective { kScore, kGoalDiff, kElo };
// "score", "goal_diff", "elo"; Parse throws std::invalid_argument listing them.
TuneObjective ParseTuneObjective(const std::string& text);
const char* TuneObjectiveName(TuneObjective objective);

// Seed sets of the run seed's streams.
std::uint64_t SearchSeedSet(std::uint64_t run_seed, std::int64_t generation);
std::uint64_t ReevalSeedSet(std::uint64_t run_seed, std::int64_t round);
// which = 0: the best and the start point against the opponents; 1: head to head.
std::uint64_t ValidationSeedSet(std::uint64_t run_seed, int which);
// The game seed of pair `pair` against opponent `opponent` (0-based): the seed of the
// gauntlet schedule's encounter (0, opponent + 1), SeedFor(S, PairIndex(0, opponent + 1,
// pair)).
std::uint64_t PairSeed(std::uint64_t seed_set, std::int64_t pair, int opponent);

// One side-swapped pair from the subject's side.
struct PairOutcome {
  double first_points = 0.0;   // subject at home: 1 win, 0.5 draw, 0 loss
  double second_points = 0.0;  // subject away
  double goal_diff = 0.0;      // mean goal difference per game over the two games
  double Points() const { return 0.5 * (first_points + second_points); }  // per game
};
// outcomes[e][p]: pair p against opponent e.
using PairTable = std::vector<std::vector<PairOutcome>>;

// An objective value (maximized sense) with its 95% interval.
struct ObjectiveEstimate {
  double value = 0.0;
  double lo = 0.0, hi = 0.0;  // 95% interval (may be infinite with one pair)
  double std_error = 0.0;     // 0 when unknown (one pair)
  std::int64_t pairs = 0;     // pairs per opponent
  std::int64_t games = 0;     // games in total
};

// The weighted objective of a table whose opponents all have the same number of pairs
// (>= 1). Per pair p the sample is sum_e w_e x_ep with weights normalized to sum 1 and
// x = points per game (score, elo) or goal difference per game (goal_diff); the mean of
// the samples has a Student-t 95% interval (stats/intervals.h). Elo: the score s over G
// = 2 * pairs games gets one draw added, s' = (s G + 0.5) / (G + 1), so a perfect
// record stays finite; Elo = ScoreToElo(s'), its interval maps the score interval the
// same way and its standard error is the delta method's. Throws std::invalid_argument
// for an empty table, unequal pair counts or weights that do not match.
ObjectiveEstimate EstimateObjective(TuneObjective objective, const PairTable& table,
                                    const std::vector<double>& weights);

// Plays a tuning run's games on its GameRun (experiments/run/game_run.h): every game
// the run asks for gets the next stream number; games already in the stream are taken
// from it (after checking their seed and teams), the rest are played.
class GamePlayer {
 public:
  GamePlayer(GameRun* run, std::shared_ptr<const MatchConfig> match)
      : run_(run), match_(std::move(match)) {}

  // Pairs [first_pair, first_pair + pairs) of `subject` against each opponent on seed
  // set `seed_set`: result[e][k] is pair first_pair + k against opponent e. Played
  // pair-major (pair k against every opponent, then pair k + 1).
  PairTable Play(const EntrantPtr& subject, const std::vector<EntrantPtr>& opponents,
                 std::uint64_t seed_set, std::int64_t first_pair, std::int64_t pairs);
  // The same for several subjects on the same seeds as ONE job list (a generation's
  // candidates, experiments/run/game_run.h GameRun::Play(parts)): subject s's games
  // follow subject s - 1's, numbered and seeded exactly as Play once per subject, in
  // turn, would; so no thread or rank idles at the end of each subject's games.
  // result[s] is subject s's table.
  // `indices` (empty = 0, 1, ..., M - 1, the opponents' places) are the opponents'
  // opponent indices for the seed contract: increasing, >= 0 (games against opponent e
  // are those of encounter (0, indices[e] + 1) of a gauntlet; result[s][e] is still in
  // the order given).
  std::vector<PairTable> PlayEach(const std::vector<EntrantPtr>& subjects,
                                  const std::vector<EntrantPtr>& opponents,
                                  std::uint64_t seed_set, std::int64_t first_pair,
                                  std::int64_t pairs,
                                  const std::vector<int>& indices = {});

  std::int64_t next_job() const { return run_->games(); }   // games asked for so far
  std::int64_t played() const { return run_->played(); }    // games played (not resumed)
  std::int64_t resumed() const { return run_->resumed(); }  // games taken from the stream
  // Every game seed handed out so far, in job order (for tests of the seed contract).
  const std::vector<std::uint64_t>& seeds() const { return seeds_; }

 private:
  GameRun* run_;
  std::shared_ptr<const MatchConfig> match_;
  std::vector<std::uint64_t> seeds_;
};

}  // namespace pitchlab
