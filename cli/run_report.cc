#include "cli/run_report.h"

namespace pitchlab {

std::string RunReportLines(const RunOutcome& r) {
  if (r.out_dir.empty()) return "";
  std::string out = "report: " + r.out_dir + "/summary.md  (" +
                    std::to_string(r.games_played) + " games played";
  if (r.games_resumed > 0) {
    out += ", " + std::to_string(r.games_resumed) + " resumed from games.jsonl";
  }
  out += ")\nfiles:";
  for (const std::string& f : r.files) out += " " + f;
  return out + "\n";
}

}  // namespace pitchlab
