#include "experiments/kinds/seeds_tables.h"

#include <fmt/format.h>

#include "experiments/report/markdown.h"

namespace pitchlab {

nlohmann::ordered_json PickKeys(const nlohmann::ordered_json& from,
                                std::initializer_list<const char*> keys) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const char* k : keys) {
    if (from.contains(k)) out[k] = from[k];
  }
  return out;
}

nlohmann::ordered_json EncounterHeadline(const nlohmann::ordered_json& encounter) {
  return PickKeys(encounter,
                  {"games", "wins", "draws", "losses", "score", "score_ci95", "elo",
                   "elo_ci95", "elo_bound", "goal_diff", "goal_diff_ci95"});
}

std::string FolderLink(const SeedHeadline& run) {
  return "[" + run.folder + "](" + run.folder + "/summary.md)";
}

std::string EncounterSeedsTable(const std::vector<SeedHeadline>& runs) {
  std::vector<std::vector<std::string>> rows;
  for (const SeedHeadline& r : runs) {
    const nlohmann::ordered_json& h = r.headline;
    rows.push_back({std::to_string(r.seed), FolderLink(r),
                    h.contains("wins")
                        ? fmt::format("{}-{}-{}", h["wins"].get<std::int64_t>(),
                                      h["draws"].get<std::int64_t>(),
                                      h["losses"].get<std::int64_t>())
                        : "n/a",
                    WithIntervalOf(h, "score"), WithIntervalOf(h, "elo"),
                    WithIntervalOf(h, "goal_diff"), h.value("result", std::string())});
  }
  return MarkdownTable(
      {"seed", "folder", "W-D-L", "score", "Elo", "goal diff / game", "SPRT"}, rows);
}

std::string ValueSeedsTable(const std::vector<SeedHeadline>& runs,
                            const std::string& label) {
  std::vector<std::vector<std::string>> rows;
  for (const SeedHeadline& r : runs) {
    const nlohmann::ordered_json& h = r.headline;
    rows.push_back(
        {std::to_string(r.seed), FolderLink(r),
         h.contains("value")
             ? WithInterval(h["value"], h.value("ci95", nlohmann::ordered_json()))
             : "see its summary"});
  }
  return MarkdownTable({"seed", "folder", label}, rows);
}

}  // namespace pitchlab
