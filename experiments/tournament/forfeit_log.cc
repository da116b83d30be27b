#include "experiments/tournament/forfeit_log.h"

#include <fmt/format.h>

#include <algorithm>

#include "experiments/run/game_outcome.h"

namespace pitchlab {

void ForfeitLog::Add(const Job& job, const nlohmann::ordered_json& game, int home_entrant,
                     int away_entrant) {
  const std::optional<GameForfeit> f = ForfeitOf(game);
  if (!f) return;
  Entrant& e = by_entrant_[f->team == 0 ? home_entrant : away_entrant];
  ++e.forfeits;
  const auto it = std::find_if(e.reasons.begin(), e.reasons.end(),
                               [&](const Reason& r) { return r.text == f->reason; });
  if (it != e.reasons.end()) {
    ++it->games;
  } else {
    e.reasons.push_back({f->reason, 1, job.index, f->tick});
  }
}

std::int64_t ForfeitLog::total() const {
  std::int64_t n = 0;
  for (const auto& [index, e] : by_entrant_) n += e.forfeits;
  return n;
}

nlohmann::ordered_json ForfeitLog::Json(const std::vector<std::string>& specs) const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& [index, e] : by_entrant_) {
    nlohmann::ordered_json reasons = nlohmann::ordered_json::array();
    for (const Reason& r : e.reasons) {
      reasons.push_back({{"reason", r.text},
                         {"games", r.games},
                         {"first_job", r.first_job},
                         {"first_tick", r.first_tick}});
    }
    out.push_back({{"entrant", specs.at(static_cast<std::size_t>(index))},
                   {"forfeits", e.forfeits},
                   {"reasons", reasons}});
  }
  return out;
}

std::string ForfeitLog::Text(const std::vector<std::string>& specs) const {
  if (by_entrant_.empty()) return "";
  std::string out =
      "Forfeits (each a loss for the team that forfeited; no replay is kept)\n";
  for (const auto& [index, e] : by_entrant_) {
    out += fmt::format("  {}: {} of its games\n",
                       specs.at(static_cast<std::size_t>(index)), e.forfeits);
    for (const Reason& r : e.reasons) {
      out += fmt::format("    {} x {} (first: job {}, tick {})\n", r.games, r.text,
                         r.first_job, r.first_tick);
    }
  }
  return out;
}

}  // namespace pitchlab
