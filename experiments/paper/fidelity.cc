#include "experiments/paper/fidelity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/interval_text.h"
#include "base/json_number.h"
#include "base/suggest.h"
#include "base/toml_section.h"

namespace pitchlab {
namespace {

const std::vector<std::string>& Teams() {
  static const std::vector<std::string> teams = {"home", "default"};
  return teams;
}

std::vector<std::string> PaperMetricKeys() {
  std::vector<std::string> keys;
  for (const TeamMetric& m : TeamMetrics()) {
    if (m.paper_home || m.paper_away) keys.push_back(m.key);
  }
  return keys;
}

std::string OursCell(const std::optional<stats::MeanSummary>& om) {
  if (!om) return "n/a";
  if (!std::isfinite(om->ci95.lo) || !std::isfinite(om->ci95.hi)) {
    return fmt::format("{:.2f}", om->mean);
  }
  if (IsZeroWidth((*om).ci95.lo, (*om).ci95.hi))
    return fmt::format("{:.2f} {}", (*om).mean, kNoSpreadText);
  return fmt::format("{:.2f} [{:.2f}, {:.2f}]", om->mean, om->ci95.lo, om->ci95.hi);
}

std::string Escape(const std::string& s) {  // a Markdown table cell
  std::string out;
  for (char ch : s) {
    if (ch == '|')
      out += "\\|";
    else if (ch == '\n')
      out += ' ';
    else
      out += ch;
  }
  return out;
}

}  // namespace

const std::vector<std::string>& FidelityCategories() {
  static const std::vector<std::string> c = {"definition", "rules", "opponent", "physics",
                                             "strategy"};
  return c;
}

std::vector<FidelityNote> FidelityNotesFromToml(const std::string& text,
                                                const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(TomlWhere(file, e.source()) + ": " +
                                std::string(e.description()));
  }
  const TomlSection top(file, root, "");
  top.CheckNoUnknownKeys({"note"});
  const std::vector<std::string> metrics = PaperMetricKeys();
  std::vector<FidelityNote> notes;
  const std::vector<const toml::table*> tables = top.Tables("note");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const TomlSection s(file, *tables[i], "note[" + std::to_string(i) + "]");
    s.CheckNoUnknownKeys({"metric", "team", "category", "evidence"});
    FidelityNote n;
    n.metric = s.Choice("metric", "", metrics);
    n.team = s.Choice("team", "", Teams());
    n.category = s.Choice("category", "", FidelityCategories());
    n.evidence = s.RequiredString("evidence", "one or more sentences of evidence");
    const TeamMetric m = *FindTeamMetric(n.metric);
    if (!(n.team == "home" ? m.paper_home : m.paper_away)) {
      throw std::invalid_argument(s.At("team") + "the paper gives no '" + n.metric +
                                  "' figure for the " + n.team + " team");
    }
    for (const FidelityNote& other : notes) {
      if (other.metric == n.metric && other.team == n.team) {
        throw std::invalid_argument(s.At("metric") + "a second note for '" + n.metric +
                                    "' of the " + n.team +
                                    " team; one per metric and team");
      }
    }
    notes.push_back(std::move(n));
  }
  return notes;
}

std::vector<FidelityNote> ReadFidelityNotes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("fidelity notes: cannot read " + Quote(path));
  std::ostringstream text;
  text << in.rdbuf();
  return FidelityNotesFromToml(text.str(), path);
}

std::vector<FidelityRow> FidelityRows(const std::vector<PaperRow>& rows,
                                      const std::vector<FidelityNote>& notes) {
  std::vector<FidelityRow> out;
  for (int side = 0; side < 2; ++side) {
    const std::string team = Teams()[side];
    for (const PaperRow& r : rows) {
      const std::optional<double>& paper =
          side == 0 ? r.metric.paper_home : r.metric.paper_away;
      if (!paper) continue;
      FidelityRow row;
      row.metric = r.metric.key;
      row.label = r.metric.label;
      row.team = team;
      row.paper_mean = *paper;
      const std::vector<double>& games =
          side == 0 ? r.metric.paper_home_games : r.metric.paper_away_games;
      if (!games.empty()) {
        row.paper_min = *std::min_element(games.begin(), games.end());
        row.paper_max = *std::max_element(games.begin(), games.end());
      }
      row.ours = side == 0 ? r.a : r.b;
      if (row.ours && row.paper_min && std::isfinite(row.ours->mean)) {
        row.inside = row.ours->mean >= *row.paper_min && row.ours->mean <= *row.paper_max;
      }
      for (const FidelityNote& n : notes) {
        if (n.metric == row.metric && n.team == team) row.note = n;
      }
      out.push_back(std::move(row));
    }
  }
  return out;
}

std::string FidelityTableMarkdown(const std::vector<FidelityRow>& rows) {
  std::string out =
      "| statistic | team | paper mean | paper range (10 games) | ours [95% CI] | "
      "inside? "
      "| why (category: evidence) |\n|---|---|---|---|---|---|---|\n";
  for (const FidelityRow& r : rows) {
    const std::string range = r.paper_min
                                  ? fmt::format("{:g}–{:g}", *r.paper_min, *r.paper_max)
                                  : std::string("n/a");
    const std::string inside = !r.inside ? "n/a" : *r.inside ? "inside" : "outside";
    std::string why;
    if (r.note) {
      why = r.note->category + ": " + r.note->evidence;
    } else if (r.inside && !*r.inside) {
      why = "not explained yet";
    }
    out += fmt::format("| {} | {} | {:g} | {} | {} | {} | {} |\n", r.label,
                       r.team == "home" ? "home" : "default team", r.paper_mean, range,
                       OursCell(r.ours), inside, Escape(why));
  }
  return out;
}

nlohmann::ordered_json FidelityTableJson(const std::vector<FidelityRow>& rows) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const FidelityRow& r : rows) {
    nlohmann::ordered_json j;
    j["metric"] = r.metric;
    j["team"] = r.team;
    j["paper"] = {{"mean", r.paper_mean},
                  {"min", r.paper_min ? nlohmann::ordered_json(*r.paper_min) : nullptr},
                  {"max", r.paper_max ? nlohmann::ordered_json(*r.paper_max) : nullptr}};
    j["ours"] = r.ours ? nlohmann::ordered_json{{"mean", JsonNumber(r.ours->mean)},
                                                {"ci95",
                                                 {JsonNumber(r.ours->ci95.lo),
                                                  JsonNumber(r.ours->ci95.hi)}}}
                       : nlohmann::ordered_json(nullptr);
    j["inside"] = r.inside ? nlohmann::ordered_json(*r.inside) : nullptr;
    if (r.note) {
      j["why"] = {{"category", r.note->category}, {"evidence", r.note->evidence}};
    } else if (r.inside && !*r.inside) {
      j["why"] = "not explained yet";
    } else {
      j["why"] = nullptr;
    }
    list.push_back(j);
  }
  return list;
}

}  // namespace pitchlab
