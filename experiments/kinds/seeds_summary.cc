#include "experiments/kinds/seeds_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "experiments/report/markdown.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json Pick(const nlohmann::ordered_json& from,
                            std::initializer_list<const char*> keys) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const char* k : keys) {
    if (from.contains(k)) out[k] = from[k];
  }
  return out;
}

// The numbers of one run that a reader compares across seeds.
nlohmann::ordered_json Headline(const std::string& kind,
                                const nlohmann::ordered_json& s) {
  static const std::initializer_list<const char*> kEncounter = {
      "games", "wins",     "draws",     "losses",    "score",         "score_ci95",
      "elo",   "elo_ci95", "elo_bound", "goal_diff", "goal_diff_ci95"};
  if (kind == "series")
    return Pick(s.value("all", nlohmann::ordered_json::object()), kEncounter);
  if (kind == "sprt") {
    nlohmann::ordered_json h = Pick(s, kEncounter);
    if (s.contains("sprt")) h["result"] = s["sprt"].value("result", std::string());
    return h;
  }
  if (kind == "tournament") {
    nlohmann::ordered_json h = nlohmann::ordered_json::object();
    for (const auto& r : s.value("ratings", nlohmann::ordered_json::array())) {
      h[r["spec"].get<std::string>()] = Pick(r, {"elo", "elo_ci95", "points", "games"});
    }
    return h;
  }
  if (kind == "tune")
    return Pick(s.value("best", nlohmann::ordered_json::object()), {"value", "ci95"});
  return nlohmann::ordered_json::object();
}

}  // namespace

std::pair<nlohmann::ordered_json, std::string> SeedsSummary(
    const std::string& name, const std::string& kind, const std::vector<SeedRun>& runs) {
  nlohmann::ordered_json j;
  j["type"] = "pitchlab_seeds";
  j["name"] = name;
  j["kind"] = kind;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const SeedRun& r : runs) {
    const nlohmann::ordered_json& s =
        r.outcome.summary.value(kind, nlohmann::ordered_json());
    list.push_back(
        {{"seed", r.seed},
         {"folder", r.folder},
         {"config_hash", r.outcome.summary.value("config_hash", std::string())},
         {"headline", Headline(kind, s)}});
  }
  j["runs"] = list;

  std::string md = fmt::format(
      "# {} over {} seeds\n\nKind {}; each seed's run is a complete "
      "folder (its summary.md has everything).\n\n",
      name, runs.size(), kind);
  std::vector<std::vector<std::string>> rows;
  if (kind == "series" || kind == "sprt") {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto& h = list[i]["headline"];
      rows.push_back({std::to_string(runs[i].seed),
                      "[" + runs[i].folder + "](" + runs[i].folder + "/summary.md)",
                      h.contains("wins")
                          ? fmt::format("{}-{}-{}", h["wins"].get<std::int64_t>(),
                                        h["draws"].get<std::int64_t>(),
                                        h["losses"].get<std::int64_t>())
                          : "n/a",
                      WithIntervalOf(h, "score"), WithIntervalOf(h, "elo"),
                      WithIntervalOf(h, "goal_diff"), h.value("result", std::string())});
    }
    md += MarkdownTable(
        {"seed", "folder", "W-D-L", "score", "Elo", "goal diff / game", "SPRT"}, rows);
  } else if (kind == "tournament") {
    std::vector<std::string> entrants;
    for (const auto& r : list) {
      for (auto it = r["headline"].begin(); it != r["headline"].end(); ++it) {
        if (std::find(entrants.begin(), entrants.end(), it.key()) == entrants.end())
          entrants.push_back(it.key());
      }
    }
    std::vector<std::string> header = {"entrant"};
    for (const SeedRun& r : runs) header.push_back("Elo, seed " + std::to_string(r.seed));
    for (const std::string& e : entrants) {
      std::vector<std::string> row = {"`" + e + "`"};
      for (const auto& r : list) {
        row.push_back(r["headline"].contains(e) ? WithIntervalOf(r["headline"][e], "elo")
                                                : "n/a");
      }
      rows.push_back(row);
    }
    md += MarkdownTable(header, rows);
  } else {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto& h = list[i]["headline"];
      rows.push_back(
          {std::to_string(runs[i].seed),
           "[" + runs[i].folder + "](" + runs[i].folder + "/summary.md)",
           h.contains("value")
               ? WithInterval(h["value"], h.value("ci95", nlohmann::ordered_json()))
               : "see its summary"});
    }
    md +=
        MarkdownTable({"seed", "folder", kind == "tune" ? "best value" : "result"}, rows);
  }
  return {j, md};
}

}  // namespace pitchlab
