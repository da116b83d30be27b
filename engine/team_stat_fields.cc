#include "engine/team_stat_fields.h"

#include <array>
#include <numeric>

namespace pitchlab {
namespace {

using Text = std::string_view;

constexpr TeamStatField Count(Text key, Text label, Text definition,
                              int TeamStats::*member) {
  return {.key = key,
          .label = label,
          .unit = "per game",
          .definition = definition,
          .type = TeamStatType::kCount,
          .count = member};
}

constexpr TeamStatField Share(Text key, Text label, Text unit, Text definition,
                              double TeamStats::*member) {
  return {.key = key,
          .label = label,
          .unit = unit,
          .definition = definition,
          .type = TeamStatType::kShare,
          .share = member};
}

constexpr TeamStatField FoulCountsOf(Text key, Text label, Text definition,
                                     FoulCounts TeamStats::*member) {
  return {.key = key,
          .label = label,
          .unit = "per game, by foul kind",
          .definition = definition,
          .type = TeamStatType::kFoulCounts,
          .fouls = member};
}

constexpr TeamStatField FoulTotal(Text key, Text label, Text definition,
                                  FoulCounts TeamStats::*member) {
  return {.key = key,
          .label = label,
          .unit = "per game",
          .definition = definition,
          .type = TeamStatType::kFoulTotal,
          .fouls = member};
}

constexpr TeamStatField LabelSharesOf(Text key, Text label, Text unit, Text definition,
                                      LabelShares TeamStats::*member) {
  return {.key = key,
          .label = label,
          .unit = unit,
          .definition = definition,
          .type = TeamStatType::kLabelShares,
          .shares = member};
}

// The definitions are the texts reports print beside each metric (see
// experiments/metrics/team_metrics.h). For stalemates, possession and passes they name
// the default rule (StatsConfig); MetricDefinition names the rule a run used.
constexpr std::array kFields = {
    Count("goals", "goals scored",
          "goals credited to the team, the opponents' own goals included",
          &TeamStats::goals),
    Count("own_goals", "own goals", "goals the team put into its own net",
          &TeamStats::own_goals),
    Count("disallowed_goals", "disallowed goals",
          "goals the team would have scored, disallowed for its own foul",
          &TeamStats::disallowed_goals),
    FoulCountsOf("fouls", "fouls by kind", "fouls called against the team, by kind",
                 &TeamStats::fouls),
    FoulTotal("fouls_total", "fouls", "fouls of every kind called against the team",
              &TeamStats::fouls),
    Count("stalemates", "stalemates",
          "stalemates charged to the team (by default: its robots pinned the ball when "
          "it was called)",
          &TeamStats::stalemates),
    Share("possession", "ball possession", "share (0..1) of the counted ticks",
          "the team's share of the ticks counted for a team (by default: it controls "
          "the ball, or did last)",
          &TeamStats::possession),
    Count("passes", "successful passes",
          "a teammate takes the ball after it travelled the pass distance (by default: "
          "takes control of it)",
          &TeamStats::passes),
    Count("shots", "shots on goal",
          "released balls on a path into the opponents' goal, confirmed",
          &TeamStats::shots),
    LabelSharesOf("mode_share", "time in each mode",
                  "share (0..1) of ticks, by mode name",
                  "share of the ticks in which the team reported each mode",
                  &TeamStats::mode_share),
    LabelSharesOf("role_share", "time in each role",
                  "share (0..1) of robot-ticks, by role name",
                  "share of the team's robot-ticks in each role", &TeamStats::role_share),
};

}  // namespace

int TeamStatField::CountOf(const TeamStats& s) const {
  if (type == TeamStatType::kFoulTotal) {
    const FoulCounts& counts = s.*fouls;
    return std::accumulate(counts.begin(), counts.end(), 0);
  }
  return s.*count;
}

std::span<const TeamStatField> TeamStatFields() { return kFields; }

const TeamStatField* FindTeamStatField(std::string_view key) {
  for (const TeamStatField& f : kFields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

}  // namespace pitchlab
