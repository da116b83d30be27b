// Plays one job: builds both teams from their definitions (nothing is parsed) and the
// match, and plays it to the end (or to the job's tick limit, from its scripted start).
// The only place that makes a Match for a run.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/match.h"
#include "engine/replay.h"
#include "experiments/run/job.h"

namespace pitchlab {

// What AuditedTeam (strategies/core/audited_team.h) saw of one team in one game.
struct TeamAudit {
  std::int64_t ticks = 0;               // decisions asked for
  std::int64_t moving_robot_ticks = 0;  // robot-ticks with a wheel command not (0, 0)
  std::array<double, kRobotsPerTeam> distance{};  // path of each robot (m)
  std::int64_t violations = 0;                    // commands out of bounds or mislabelled
  std::string first_violation;  // "tick 12: robot 3 wheel speed nan"; "" when none
};

struct PlayedGame {
  MatchResult result;
  std::optional<Replay> replay;  // when recorded
  // The teams' audits, [kHome] and [kAway], when the job asked for them (Job::audit).
  std::optional<std::array<TeamAudit, kTeams>> audit;
};

PlayedGame PlayGame(const Job& job, bool record_replay = false);

// The replay of `job`, played again with recording on. Throws std::logic_error when its
// match hash is not `expected_hash` (the game is not reproducible: a determinism bug).
Replay RecordGame(const Job& job, std::uint64_t expected_hash);

}  // namespace pitchlab
