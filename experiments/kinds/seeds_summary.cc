#include "experiments/kinds/seeds_summary.h"

#include <fmt/format.h>

namespace pitchlab {

std::pair<nlohmann::ordered_json, std::string> SeedsSummary(
    const std::string& name, const Kind& kind, const std::vector<SeedRun>& runs) {
  const std::string kind_name(kind.name());
  nlohmann::ordered_json j;
  j["type"] = "pitchlab_seeds";
  j["name"] = name;
  j["kind"] = kind_name;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::vector<SeedHeadline> headlines;
  for (const SeedRun& r : runs) {
    SeedHeadline h{
        r.seed, r.folder,
        kind.SeedsHeadline(r.outcome.summary.value(kind_name, nlohmann::ordered_json()))};
    list.push_back(
        {{"seed", r.seed},
         {"folder", r.folder},
         {"config_hash", r.outcome.summary.value("config_hash", std::string())},
         {"headline", h.headline}});
    headlines.push_back(std::move(h));
  }
  j["runs"] = list;
  std::string md = fmt::format(
      "# {} over {} seeds\n\nKind {}; each seed's run is a complete "
      "folder (its summary.md has everything).\n\n",
      name, runs.size(), kind_name);
  md += kind.SeedsTable(headlines);
  return {j, md};
}

}  // namespace pitchlab
