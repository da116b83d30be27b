#include "experiments/tournament/encounter_stats.h"

#include <cmath>
#include <stdexcept>

#include "base/json_number.h"
#include "experiments/metrics/team_metrics.h"
#include "experiments/metrics/team_stats_json.h"

namespace pitchlab {

void EncounterStats::Add(const Job& job, const nlohmann::ordered_json& game) {
  tally_.Add(job, game);
  const auto& stats = game.at("stats");
  // From a's side: a is at home in the first game of a pair (side 0).
  const TeamStats sa = TeamStatsFromJson(stats.at(job.side == 0 ? "home" : "away"));
  const TeamStats sb = TeamStatsFromJson(stats.at(job.side == 0 ? "away" : "home"));
  const Values a = TeamMetricValues(sa, sb);
  const Values b = TeamMetricValues(sb, sa);
  if (job.pair != open_pair_) {
    open_pair_ = job.pair;
    open_[0] = a;
    open_[1] = b;
    return;
  }
  // The pair is complete: its mean per game is one sample (a metric missing from one
  // game, a mode reported in only one, counts 0 there).
  const std::array<const Values*, 2> second = {&a, &b};
  for (int s = 0; s < 2; ++s) {
    std::map<std::string, double> sum;
    const std::array<const Values*, 2> games = {&open_[s], second[s]};
    for (const Values* game : games) {
      for (const auto& [k, v] : *game) {
        if (!samples_[s].contains(k)) {
          names_[s].push_back(k);
          samples_[s][k].assign(pair_count_,
                                0.0);  // a metric first seen now was 0 before
        }
        sum[k] += 0.5 * v;
      }
    }
    for (auto& [k, xs] : samples_[s]) xs.push_back(sum[k]);
  }
  ++pair_count_;
  open_pair_ = -1;
}

const std::vector<std::string>& EncounterStats::StatNames(int side) const {
  return names_[side];
}

stats::MeanSummary EncounterStats::Stat(const std::string& name, int side) const {
  const auto it = samples_[side].find(name);
  if (it == samples_[side].end()) {
    throw std::invalid_argument("encounter statistics: no statistic '" + name +
                                "' (or no complete pair yet)");
  }
  return stats::SummarizeMean(it->second, name.c_str());
}

nlohmann::ordered_json MeanJson(const stats::MeanSummary& m) {
  nlohmann::ordered_json j;
  j["mean"] = JsonNumber(m.mean);
  j["ci95"] = {JsonNumber(m.ci95.lo), JsonNumber(m.ci95.hi)};
  return j;
}

nlohmann::ordered_json EncounterStats::Json(const std::string& a,
                                            const std::string& b) const {
  nlohmann::ordered_json j = EncounterJson(a, b, tally_);
  nlohmann::ordered_json st;
  for (int s = 0; s < 2; ++s) {
    nlohmann::ordered_json team = nlohmann::ordered_json::object();
    if (pair_count_ > 0) {
      for (const std::string& n : StatNames(s)) team[n] = MeanJson(Stat(n, s));
    }
    st[s == 0 ? "a" : "b"] = team;
  }
  j["stats"] = st;
  return j;
}

}  // namespace pitchlab
