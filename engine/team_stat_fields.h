// The per-team statistics of TeamStats (engine/match_stats.h), declared once: one row
// per statistic, in the order of every output. Its key is its name and its JSON key;
// the row gives a label and unit for tables, the one-sentence definition reports
// print (the full definitions are match_stats.h's header comment), the kind of value
// and the TeamStats member that holds it.
//
// Everything that lists statistics iterates this table, switching on the row's type
// only: the statistics JSON of a game and its validation
// (experiments/metrics/team_stats_json.h), the result's encoding between MPI ranks
// (experiments/run/mpi/wire.h) and the metric table
// (experiments/metrics/team_metrics.h), where every count is a per-game metric. A new
// statistic is a TeamStats member, its computation in StatsRecorder and one row here.
#pragma once

#include <span>
#include <string_view>

#include "engine/match_stats.h"

namespace pitchlab {

enum class TeamStatType {
  kCount,        // an int member: events in the game, >= 0
  kShare,        // a double member in [0, 1]
  kFoulCounts,   // a FoulCounts member: counts by FoulKind (kNone, always 0, unlisted)
  kFoulTotal,    // derived, not stored: the sum of a FoulCounts member's counts
  kLabelShares,  // a LabelShares member: shares in [0, 1] by label name
};

struct TeamStatField {
  std::string_view key;         // the name, and the JSON key: "passes"
  std::string_view label;       // for tables: "successful passes"
  std::string_view unit;        // "per game" for counts
  std::string_view definition;  // how it is measured, in one sentence
  TeamStatType type = TeamStatType::kCount;
  // The member holding the value: the one of the row's type (kFoulTotal: the counts it
  // sums); the others are null.
  int TeamStats::*count = nullptr;
  double TeamStats::*share = nullptr;
  FoulCounts TeamStats::*fouls = nullptr;
  LabelShares TeamStats::*shares = nullptr;

  // An integer per game: kCount or kFoulTotal.
  bool IsCount() const {
    return type == TeamStatType::kCount || type == TeamStatType::kFoulTotal;
  }
  // The value of a count (IsCount()) in `s`.
  int CountOf(const TeamStats& s) const;
};

// Every statistic, in output order: goals, own_goals, disallowed_goals, fouls,
// fouls_total, stalemates, possession, passes, shots, mode_share, role_share.
std::span<const TeamStatField> TeamStatFields();

// The row of `key`, or nullptr.
const TeamStatField* FindTeamStatField(std::string_view key);

}  // namespace pitchlab
