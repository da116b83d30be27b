// Jobs of a run: every game of an experiment, numbered. Pairing (which games exist) is
// separate from playing them (game_run.h), as in fastchess: a schedule is a pure
// function of the run's definition.
//
// THE SEED CONTRACT (every command that plays games follows it; docs/determinism.md):
//   Games come in side-swapped pairs. Pair p of the encounter between entrants a < b
//   has the pair index k = EncounterNumber(a, b) * 2^32 + p, with EncounterNumber(a, b)
//   = b(b - 1)/2 + a (the encounters numbered (0,1), (0,2), (1,2), (0,3), ...; an
//   entrant against itself, as in `pitchlab bench`, is 2^31 + a), and is
//   two jobs, entrant a at home and entrant b at home, both played with the seed
//   SeedFor(S, k). A pair's seed depends only on its two entrants' places and its pair
//   number: never on how many entrants or pairs the run has, so a run extended with
//   more pairs or with entrants added at the end keeps every game it played (and a
//   run's first encounter, the only one of a series, has k = p). S is the run seed for
//   `match`, `tournament`, `test`, `check` (experiments/check/strategy_check.h: game k
//   of `check --strategy X --opponent O --seed S` is game k of `match --home X --away O
//   --seed S`), `scenario` (the file's `seed`: experiments/scripted/scenario_run.h),
//   `bench` and the series, tournament and sweep kinds of `run`;
//   a tuning run draws one S per phase from its run seed (experiments/tune/
//   tune_objective.h: search generation g, re-evaluation round r, validation), so all
//   candidates of a generation meet the same seeds. So `pitchlab match --home A --away
//   B --games 2N --seed S` plays, game for game, the games of `pitchlab tournament
//   --entrants 'A;B' --pairs N --seed S`. A game's outcome is a pure function of (match
//   config, both teams' definitions, seed): never of the thread, the rank or the order
//   in which jobs are played.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/match_config.h"
#include "experiments/run/scripted_start.h"
#include "strategies/core/registry.h"

namespace pitchlab {

// An entrant of a run: its spec as the run names it (what game lines record: paths as
// written) and its definition, resolved once for every game it plays (its paths read
// from def->base_dir, the folder of the config that names it).
struct Entrant {
  std::string spec;
  StrategyDefPtr def;
};
using EntrantPtr = std::shared_ptr<const Entrant>;

// Resolves `spec` once, its relative paths read from `base_dir` ("" = the current
// directory; registry.h). Throws std::invalid_argument as ResolveStrategy does.
EntrantPtr MakeEntrant(const std::string& spec, const std::string& base_dir = "");
// An entrant from a definition built without text (a sweep point, a tuning candidate):
// named by its canonical spec.
EntrantPtr MakeEntrant(StrategyDef def);
std::vector<EntrantPtr> MakeEntrants(const std::vector<std::string>& specs,
                                     const std::string& base_dir = "");
// "" when no two entrants are the same team, else what is wrong: "entrants 1 and 3
// ('chaser' and 'chaser(wall_margin=0.08)') are the same team; every entrant must
// differ" (1-based). Checked before any game: a duplicate would only fail at the end.
std::string DuplicateEntrantError(const std::vector<EntrantPtr>& entrants);

struct Job {
  std::int64_t index = 0;  // number in the run's stream (game lines are in this order)
  int encounter = 0;       // index into the schedule's encounter list
  std::int64_t pair = 0;   // pair number within the encounter
  int side = 0;            // 0: entrant a at home; 1: sides swapped
  EntrantPtr home, away;
  std::shared_ptr<const MatchConfig> match;
  std::uint64_t seed = 0;
  // Both teams are played through AuditedTeam (strategies/core/audited_team.h), which
  // changes nothing in the game, and the played game carries their audits (`pitchlab
  // check`).
  bool audit = false;
  // The match begins from this start instead of its kick-off (a scenario); null: the
  // kick-off, as every run's games.
  std::shared_ptr<const ScriptedStart> start;
  // Decision ticks to play at most (a scenario's seconds); 0: the whole match.
  std::int64_t tick_limit = 0;
  // The played game carries its replay for the caller (a scenario lists its calls),
  // whatever the run's kept-replay selection.
  bool return_replay = false;

  const std::string& home_spec() const { return home->spec; }
  const std::string& away_spec() const { return away->spec; }
};

struct EncounterDef {
  int a = 0, b = 0;  // entrant indices
  // The match conditions of this encounter's games (a sweep over match conditions);
  // null = the schedule's.
  std::shared_ptr<const MatchConfig> match;
};

// Round robin: every unordered pair of entrants (i < j), in lexicographic order.
std::vector<EncounterDef> RoundRobin(int entrants);
// Gauntlet: each of the first `candidates` entrants against every other entrant that is
// not a candidate (the pool).
std::vector<EncounterDef> Gauntlet(int entrants, int candidates);

// The pair index of pair `pair` of the encounter between entrants `a` and `b` (either
// order): EncounterNumber(min, max) * 2^32 + pair (the seed contract above).
std::uint64_t PairIndex(int a, int b, std::int64_t pair);
// The most entrants a schedule may have: their encounter numbers stay below 2^31, where
// the self-pairings' begin.
inline constexpr int kMaxScheduleEntrants = 65536;
// The most pairs an encounter may have: pair numbers fill the low 32 bits of PairIndex.
inline constexpr std::int64_t kMaxEncounterPairs = std::int64_t{1} << 32;

// The jobs of `pairs` pairs per encounter, pair-major (pair 0 of every encounter, then
// pair 1, ...) so a run cut short still covers every encounter evenly. Job 2i + s is
// side s of the i-th pair in that order; its seed follows the contract above. No two
// encounters may name the same two entrants (they would share their seeds). Jobs are made
// on demand (At), so a schedule of any length costs the same memory.
class Schedule {
 public:
  Schedule(std::vector<EntrantPtr> entrants, std::vector<EncounterDef> encounters,
           std::int64_t pairs, std::uint64_t run_seed,
           std::shared_ptr<const MatchConfig> match);
  std::int64_t size() const {
    return 2 * pairs_ * static_cast<std::int64_t>(encounters_.size());
  }
  // Job `index` with its place in the schedule (Job::index = index).
  Job At(std::int64_t index) const;
  const std::vector<EntrantPtr>& entrants() const { return entrants_; }
  const std::vector<EncounterDef>& encounters() const { return encounters_; }
  std::int64_t pairs() const { return pairs_; }
  const MatchConfig& match() const { return *match_; }

 private:
  std::vector<EntrantPtr> entrants_;
  std::vector<EncounterDef> encounters_;
  std::int64_t pairs_;
  std::uint64_t run_seed_;
  std::shared_ptr<const MatchConfig> match_;
};

}  // namespace pitchlab
