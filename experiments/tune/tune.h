// The tuning driver: searches a strategy's declared tunable parameters by playing
// matches, and proves the result on fresh seeds.
//
//   search space (the strategy's ParamTable tunables, tune_space.h)
//   -> optimizer Ask -> every candidate of the batch plays the SAME seeds against every
//      opponent (common random numbers), side-swapped pairs, on the batch runner
//   -> Tell; the incumbent (and the leader) re-evaluated on fresh seeds
//   -> best = the optimizer's Recommendation (best pooled mean of re-evaluated
//      candidates, never the luckiest sample)
//   -> validation on seeds never used in the search: the best and the start point against
//      each opponent (paired, 95% interval of the difference) and the best head to head
//      against the strategy's own defaults (Elo with 95% interval, SPRT).
//
// Everything is a pure function of the definition and the game results: one JSONL game
// stream (games.jsonl in out_dir, header = this definition) is the checkpoint, jobs are
// numbered in the order the loop asks for them, and a rerun feeds games from the stream
// until it runs out, then plays on. An interrupted run rerun with the same definition
// therefore ends with byte-identical files. `pitchlab verify` runs the same loop fed
// by the stream alone (ReplayTune, below) to check every line against the game the loop
// asks for.
//
// The run writes games.jsonl in out_dir (every game in job order: the checkpoint) and
// returns the texts of its other files, which the experiment runner writes
// (experiments/kinds/experiment_runner.h) beside summary.json:
//   trace.jsonl/csv  one line per evaluation (search, reeval, validation)
//   best.toml        the best parameters, loadable as `strategy(params=DIR/best.toml)`
//   validation.json  the validation summary
//   convergence.svg  best re-evaluated value and search values per generation
//
// HALL OF FAME (hall_of_fame = N > 0; 0, the default, changes nothing: not one byte of
// any file). The run adds its own champions to the opponents as it goes, so the search
// cannot overfit the fixed opponents (co-evolution, as in a self-play league):
//   - Cadence. Before generation g >= 1 (after its Ask, once its games fit the budget),
//     the recommendation (below) is compared with the one considered before the
//     previous generation; when it changed and it differs from every opponent (the
//     fixed ones and the current champions: same resolved definition = same team), it
//     joins as a champion: the tuned strategy with the point's typed values
//     (TuneSpace::DefFor, WithValues; named by its canonical spec, shortest round-trip
//     numbers). At most N are kept: the oldest leaves when an (N+1)-th comes. Every
//     evaluation of generation g (search and re-evaluation) plays the fixed opponents
//     and the champions of g; each champion weighs hall_of_fame_weight in the
//     objective beside the fixed opponents' weights (all normalized together).
//   - (a) Seeds. The fixed opponents have opponent indices 0..M-1; the j-th champion
//     ever admitted (j = 0, 1, ...) has index M + j for as long as it is kept, never
//     reused (a champion dropped and admitted again gets a new one). Pair p against
//     opponent index i on seed set S has the seed PairSeed(S, p, i) (tune_objective.h),
//     the gauntlet encounter (0, i + 1): so every game is a pure function of (run
//     seed, phase and generation, opponent index, pair), whoever else plays.
//   - (b) Fair comparison. The champions change from one generation to the next, so
//     values measured against them are not comparable across generations. The
//     optimizer is told the whole generation's value (within one Ask batch every
//     candidate meets the same opponents on the same seeds: its ranking is fair), but
//     the recommendation (the reported best, the candidate re-evaluated as leader, the
//     convergence curve, the next champion) is chosen on the fixed opponents alone:
//     every evaluation's games against them are pooled in an archive of their own, and
//     the best is its lowest pooled mean among candidates evaluated twice or more (the
//     optimizer's own rule, Recommendation), else among those evaluated once (never
//     the optimizer's values, which count the champions' games). The fixed opponents are
//     the one yardstick that never moves; the champions only steer the search.
//   - (c) Validation plays the best and the start against every fixed opponent AND
//     every champion kept at the end (rows marked "champion" with their opponent
//     index, on the same validation seeds by index), and the head to head against the
//     defaults with its SPRT; "weighted" is over the fixed opponents (the yardstick).
//     The best may be a champion itself: that row is then the best against its copy.
//   - (d) The stream's header records {"hall_of_fame": {"size", "weight"}} (only when
//     N > 0), so a rerun with other settings refuses the stream. The trace has an
//     "admit" / "drop" line per change of the hall (subject "champion", against its
//     spec, its opponent_index) and a pool_value (the yardstick) per evaluation;
//     summary.json's "hall_of_fame" lists every champion with its values, index and
//     the generations it was admitted and dropped.
// Champions stop being admitted when the schedule could not number another entrant
// (kMaxScheduleEntrants, job.h).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/run/run_context.h"
#include "experiments/run/stream/stream_replay.h"

namespace pitchlab {

// A parameter to tune, optionally with narrower bounds than its declared range (real
// units; both or neither).
struct TunedParam {
  std::string name;
  std::optional<double> lo, hi;
};

// An opponent and its weight in the objective (> 0; weights are normalized).
struct TuneOpponent {
  std::string spec;
  double weight = 1.0;
};

// What is tuned, against whom and how; the run's seed, its pairs per candidate and
// opponent (RunContext::pairs), its match conditions, the folder relative paths in the
// specs are read from, and how it runs (threads, output folder, progress) are its
// RunContext's (experiments/run/run_context.h).
struct TuneDef {
  std::string strategy = "principle";  // registry name of the strategy to tune
  // The parameters to tune, in this order; ignored when tune_all.
  std::vector<TunedParam> tune;
  bool tune_all = false;  // every tunable parameter of the table, in table order
  // Fixed values (name -> spec text, e.g. "0.8") applied to every game of the tuned
  // strategy; a fixed parameter cannot be tuned.
  std::vector<std::pair<std::string, std::string>> fixed;
  // Start point overrides of tuned parameters (name -> spec text, e.g. k1 -> "0.05");
  // the others start at their defaults (clamped into overridden bounds).
  std::vector<std::pair<std::string, std::string>> start;
  // At least one. A pool file ([tune] pool, --against @FILE) is read into this list by
  // the config loader or the command (experiments/config/opponent_pool.h): the run is
  // the one with its opponents listed.
  std::vector<TuneOpponent> opponents;
  // Hall of fame (above): how many champions are kept (0 = off) and the objective
  // weight of each (> 0, beside the opponents' weights).
  std::int64_t hall_of_fame = 0;
  double hall_of_fame_weight = 1.0;
  // "score" (points per game, [0, 1]), "goal_diff" (mean goal difference per game) or
  // "elo" (logistic Elo of the score, with one draw added so it stays finite). All are
  // maximized; the optimizer minimizes the negative.
  std::string objective = "goal_diff";
  std::string algorithm = "cmaes";                       // optimizer/optimizer.h names
  std::map<std::string, std::string> algorithm_options;  // passed to the algorithm
  int population = 0;  // candidates per Ask (0 = the algorithm's default)
  double step = 0.3;   // initial step, normalized (CMA-ES sigma0)
  // Games the search may play in total (search + re-evaluation); validation is extra.
  std::int64_t budget_games = 400;
  // Pairs per opponent per re-evaluation (0 = the run's pairs per candidate).
  std::int64_t reeval_pairs = 0;
  // Racing: play a batch's pairs in rounds of race_round_pairs and stop playing
  // candidates clearly worse than the batch leader (one-sided z test, racing.h).
  bool racing = false;
  std::int64_t race_round_pairs = 2;
  double race_z = 1.645;
  std::int64_t validation_pairs = 40;  // pairs per validation encounter (0 = none)
  // SPRT of the head-to-head best vs defaults (logistic Elo, pentanomial).
  double sprt_elo0 = 0.0, sprt_elo1 = 10.0, sprt_alpha = 0.05, sprt_beta = 0.05;
};

struct TuneResult {
  std::vector<std::pair<std::string, double>> best;  // tuned parameters, real units
  std::string best_spec;    // the strategy with every fixed and tuned value
  std::string start_spec;   // the start point as a spec
  double best_value = 0.0;  // pooled re-evaluated objective value (maximized sense)
  double best_lo = 0.0, best_hi = 0.0;  // its 95% interval
  std::int64_t best_games = 0;          // games behind best_value
  std::int64_t evaluations = 0;         // trace lines of kind search + reeval
  std::int64_t games_played = 0;        // games played by this call
  std::int64_t games_resumed = 0;       // games read back from the stream
  nlohmann::ordered_json validation;    // as validation.json (null when none)
  nlohmann::ordered_json summary;       // the run's part of summary.json
  // The files above other than games.jsonl: name in the output folder -> text.
  std::vector<std::pair<std::string, std::string>> files;
};

// Everything that defines the run's games and decisions, fully resolved (the search
// space with its bounds and start, the fixed values, every opponent resolved): the
// stream's header and the tune part of the resolved experiment config. Threads,
// progress and the output folder are left out (they change no result). Throws
// std::invalid_argument as RunTune does for a bad definition.
nlohmann::ordered_json TuneRunJson(const TuneDef& def, const RunContext& run);

// The definition and the games' part of the run a tuning stream's header "run" holds
// (TuneRunJson's inverse; the rest of the RunContext at its defaults, one thread, no
// output folder, no progress): the specs are read relative to `base_dir` (the folder
// the run read them from); TuneRunJson of the result is the header again. Throws
// std::runtime_error "the header's 'run.KEY' ..." for a key missing or of another type.
struct TuneRunDef {
  TuneDef def;
  RunContext run;
};
TuneRunDef TuneRunFromJson(const nlohmann::ordered_json& header_run,
                           const std::string& base_dir);

// Every check that can refuse the run, and nothing written: the definition's ranges
// (CheckTuneDef, tune_def.h), the strategy, parameters and opponents resolved, the
// optimizer made from its name and options, and the budget against the smallest
// meaningful one (TuneBudgetFloor, tune_def.h). Throws std::invalid_argument naming the
// field. RunTune and TuneRunJson (the kind's resolved config, which the experiment
// runner builds before it creates the folder) call it first.
void ValidateTuneDef(const TuneDef& def, const RunContext& run);

// Runs (or resumes) the tuning. Throws std::invalid_argument naming the field for a bad
// definition (ValidateTuneDef: unknown strategy or parameter with "did you mean", bad
// bounds, no opponent, bad weight, unknown objective or algorithm, bad algorithm
// options, budget below the smallest meaningful one...) before anything is written (the
// stream's header included), and std::runtime_error for I/O errors or a stream of
// another run.
TuneResult RunTune(const TuneDef& def, const RunContext& run);

// Follows the run `def` and `run` define through its recorded stream (`pitchlab verify`,
// stream_replay.h): the same loop as RunTune's, every game it asks for (search,
// re-evaluation, validation) answered by `replay` instead of played, so that the games
// the stream holds are checked against the games the run asks for given their results.
// Writes nothing. Throws std::invalid_argument as RunTune does for a bad definition.
StreamReplayReport ReplayTune(const TuneDef& def, const RunContext& run,
                              StreamReplay* replay);

}  // namespace pitchlab
