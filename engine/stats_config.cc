#include "engine/stats_config.h"

#include <stdexcept>

#include "base/number_format.h"
#include "base/suggest.h"

namespace pitchlab {
namespace {

template <typename Rule>
Rule ParseRule(std::string_view field, std::string_view name,
               const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Rule>(i);
  }
  throw std::invalid_argument("match condition " + Quote(field) + " = " + Quote(name) +
                              " is not a definition; allowed: " + JoinNames(names) +
                              SuggestionSuffix(name, names));
}

std::string Metres(double v) { return FormatDouble(v) + " m"; }

}  // namespace

StatsConfig LegacyStatsConfig() {
  StatsConfig c;
  c.possession = PossessionDefinition::kControl;
  c.passes = PassDefinition::kTouch;
  c.stalemates = StalemateAttribution::kHalf;
  return c;
}

const std::vector<std::string>& PossessionDefinitionNames() {
  static const std::vector<std::string> names = {"control", "last_touch", "nearest_team"};
  return names;
}
const std::vector<std::string>& PassDefinitionNames() {
  static const std::vector<std::string> names = {"control", "touch"};
  return names;
}
const std::vector<std::string>& StalemateAttributionNames() {
  static const std::vector<std::string> names = {"pinning", "half", "nobody"};
  return names;
}

std::string PossessionDefinitionName(PossessionDefinition rule) {
  return PossessionDefinitionNames().at(static_cast<std::size_t>(rule));
}
std::string PassDefinitionName(PassDefinition rule) {
  return PassDefinitionNames().at(static_cast<std::size_t>(rule));
}
std::string StalemateAttributionName(StalemateAttribution rule) {
  return StalemateAttributionNames().at(static_cast<std::size_t>(rule));
}

std::string PossessionDefinitionText(const StatsConfig& c) {
  switch (c.possession) {
    case PossessionDefinition::kControl:
      return "'control': the team whose robot nearest the ball is within " +
             Metres(c.control_distance) +
             " of it and nearer than every opponent, kept while nobody is that near";
    case PossessionDefinition::kLastTouch:
      return "'last_touch': the team that touched the ball last";
    case PossessionDefinition::kNearestTeam:
      return "'nearest_team': the team whose robot is nearest the ball, at any distance";
  }
  return "?";
}

std::string PassDefinitionText(const StatsConfig& c) {
  switch (c.passes) {
    case PassDefinition::kControl:
      return "'control': a teammate controls the ball (nearest within " +
             Metres(c.control_distance) +
             ", nearer than every opponent) after it travelled " +
             Metres(c.min_pass_distance) + " from where the passer last controlled it";
    case PassDefinition::kTouch:
      return "'touch': the next robot to touch the ball is a teammate, after it "
             "travelled " +
             Metres(c.min_pass_distance);
  }
  return "?";
}

std::string StalemateAttributionText(const StatsConfig& c) {
  switch (c.stalemates) {
    case StalemateAttribution::kPinning:
      return "'pinning': charged to each team with a robot within " +
             Metres(c.pin_distance) + " of the ball when the stalemate is called";
    case StalemateAttribution::kHalf:
      return "'half': charged to the team in whose half (or goal area) the ball is";
    case StalemateAttribution::kNobody:
      return "'nobody': charged to no team";
  }
  return "?";
}

PossessionDefinition ParsePossessionDefinition(std::string_view name) {
  return ParseRule<PossessionDefinition>("stats.possession", name,
                                         PossessionDefinitionNames());
}
PassDefinition ParsePassDefinition(std::string_view name) {
  return ParseRule<PassDefinition>("stats.passes", name, PassDefinitionNames());
}
StalemateAttribution ParseStalemateAttribution(std::string_view name) {
  return ParseRule<StalemateAttribution>("stats.stalemates", name,
                                         StalemateAttributionNames());
}

}  // namespace pitchlab
