#include "experiments/run/game_outcome.h"

#include <stdexcept>

namespace pitchlab {

std::optional<GameForfeit> ForfeitOf(const nlohmann::ordered_json& game) {
  const auto it = game.find("forfeit");
  if (it == game.end()) return std::nullopt;
  const std::string team = it->at("team").get<std::string>();
  if (team != "home" && team != "away") {
    throw std::invalid_argument(
        "game line: forfeit.team must be \"home\" or \"away\"; got '" + team + "'");
  }
  return GameForfeit{team == "home" ? 0 : 1, it->at("tick").get<std::int64_t>(),
                     it->at("reason").get<std::string>()};
}

TeamOutcome OutcomeFor(const nlohmann::ordered_json& game, int team) {
  const nlohmann::ordered_json& score = game.at("score");
  TeamOutcome o;
  o.goals = score.at(team == 0 ? 0 : 1).get<int>();
  o.against = score.at(team == 0 ? 1 : 0).get<int>();
  const std::optional<GameForfeit> f = ForfeitOf(game);
  if (f) {
    o.forfeited = f->team == team;
    o.points = o.forfeited ? 0.0 : 1.0;
  } else {
    o.points = o.goals > o.against ? 1.0 : (o.goals == o.against ? 0.5 : 0.0);
  }
  return o;
}

}  // namespace pitchlab
