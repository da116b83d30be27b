// A match: two teams, one field, the referee, statistics, an optional replay and the
// match hash. Deterministic: the same config, seed and teams give the same hash.
//
// One tick (see README.md, "One tick"):
//   views (own frame, camera noise/latency) -> teams decide -> drive model + Box2D
//   sub-steps -> facts read after the step -> referee -> restart placement ->
//   statistics, replay record, hash.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "base/rng.h"
#include "engine/match_config.h"
#include "engine/match_stats.h"
#include "engine/referee/referee.h"
#include "engine/replay.h"
#include "engine/state_hash.h"
#include "engine/team.h"

namespace pitchlab {

class PhysicsWorld;

// A team that could not go on (it threw TeamFailure, engine/team.h): the match ended
// there, and whoever tallies it counts a loss for that team whatever the score.
struct Forfeit {
  int team = kHome;       // kHome or kAway
  std::int64_t tick = 0;  // the decision tick it failed at (0: in Reset, before play)
  std::string reason;     // TeamFailure::what()
};

struct MatchResult {
  std::array<int, kTeams> score{0, 0};  // as it stood at the end (or at the forfeit)
  MatchStats stats;
  std::uint64_t hash = 0;
  std::int64_t ticks = 0;  // ticks played
  std::optional<Forfeit> forfeit;
};

// A team that throws TeamFailure from Reset or Decide forfeits: the match ends at once
// (Finished() is true, no further tick is played) and Result().forfeit says who, when
// and why. Teams are asked in order, home first, so when both would fail at the same
// tick the home team's failure is the one recorded.
class Match {
 public:
  // `home` and `away` must outlive the match. Reset(seed) is called on both.
  // The statistics are measured as config.stats says.
  Match(const MatchConfig& config, Team& home, Team& away, std::uint64_t seed);
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  // Keep a replay of every tick (call before the first Step).
  void RecordReplay(bool on) { record_replay_ = on; }

  // Plays one decision tick. Returns false once the match is over.
  bool Step();
  // Plays to the end and returns the result.
  MatchResult Run();
  bool Finished() const { return finished_; }

  const WorldState& world() const { return world_; }
  const MatchConfig& config() const { return config_; }
  MatchResult Result() const;
  // The replay recorded so far (header filled in); empty ticks unless RecordReplay(true).
  Replay TakeReplay();

  // The view team `team` gets of `world`, without camera effects (exposed for tests and
  // for strategies' unit tests).
  static TeamView MakeView(const MatchConfig& config, const WorldState& world, int team);

  // Moves bodies for scripted tests (zero velocities unless given). The referee keeps
  // its memory (counters, last touch, violations): a test hook, see StartFrom.
  void SetWorldState(const WorldState& state);
  // Starts the match afresh from `state` (a scenario): the world becomes `state`, the
  // referee forgets everything (Referee::Reset), and the statistics, the match hash,
  // the camera history and the replay start again. With `kickoff_team` (kHome or
  // kAway) that team's kick-off is placed as at the start of a match (the placement
  // ignores the given poses); without, play goes on from the given poses and
  // velocities (game state kPlay, restart team -1). The clock, half and score are
  // those of `state`. Call before the first Step. Throws std::invalid_argument for a
  // kickoff_team that is not 0 or 1.
  void StartFrom(const WorldState& state, std::optional<int> kickoff_team);
  // Sub-steps used by the last tick (adaptive, >= config.substeps).
  int last_substeps() const { return last_substeps_; }

  // The view team `team` gets at the coming tick, camera noise and latency included:
  // the first call of a tick computes both teams' views (home first, drawing the camera
  // noise in the order Step would), and Step hands the teams those same views, so
  // looking at a view changes nothing. For a team driven from outside (the Python
  // environment: observe, then decide). Valid until the next Step.
  const TeamView& NextView(int team);
  // The referee's call of the last tick (goal, foul, stalemate, half or full time), or
  // none. Reset by every Step.
  const std::optional<Call>& last_call() const { return last_call_; }

 private:
  TeamView CameraView(int team);
  void ApplyCall(const Call& call);
  // Records team `team`'s failure at the current tick and ends the match.
  void Forfeited(int team, const TeamFailure& failure);

  MatchConfig config_;
  std::array<Team*, kTeams> teams_;
  std::uint64_t seed_;
  Rng camera_rng_;
  Rng placement_rng_;  // restart jitter (MatchConfig::placement_jitter)
  std::unique_ptr<PhysicsWorld> physics_;
  Referee referee_;
  StatsRecorder stats_;
  StateHash hash_;
  WorldState world_;
  std::deque<WorldState> history_;  // for camera latency
  std::int64_t ticks_per_half_;
  double restart_until_ = 0.0;  // restart game state shown until this time (s)
  bool finished_ = false;
  bool record_replay_ = false;
  int last_substeps_ = 1;
  std::optional<Forfeit> forfeit_;
  std::optional<std::array<TeamView, kTeams>> next_views_;  // NextView's, for Step
  std::optional<Call> last_call_;
  Replay replay_;
};

}  // namespace pitchlab
