#include "experiments/kinds/tournament/standings_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

#include "base/text_file.h"
#include "engine/match_config_fields.h"
#include "engine/match_config_json.h"
#include "experiments/report/markdown.h"

namespace pitchlab {
namespace {

using nlohmann::ordered_json;

constexpr std::size_t kMaxSummaryBytes = 64 << 20;

ordered_json ReadJson(const std::string& path, const std::string& what) {
  const std::string text = ReadTextFile(path, what, kMaxSummaryBytes);
  const ordered_json j = ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded())
    throw std::invalid_argument(path + ": not valid JSON (" + what + ")");
  return j;
}

double Num(const ordered_json& v, double fallback) {
  return v.is_number() ? v.get<double>() : fallback;
}

// The ratings best first (ties keep the entrants' order), as summary.md ranks them.
std::vector<ordered_json> Ranked(const ordered_json& tournament) {
  std::vector<ordered_json> r(tournament["ratings"].begin(), tournament["ratings"].end());
  std::stable_sort(r.begin(), r.end(), [](const ordered_json& a, const ordered_json& b) {
    return Num(a["elo"], -INFINITY) > Num(b["elo"], -INFINITY);
  });
  return r;
}

// Average ranks (1 = best) by spec.
std::map<std::string, double> AverageRanks(const std::vector<ordered_json>& ranked) {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < ranked.size();) {
    std::size_t j = i;
    while (j + 1 < ranked.size() &&
           Num(ranked[j + 1]["elo"], -INFINITY) == Num(ranked[i]["elo"], -INFINITY)) {
      ++j;
    }
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) out[ranked[k]["spec"].get<std::string>()] = rank;
    i = j + 1;
  }
  return out;
}

double Spearman(const std::map<std::string, double>& a,
                const std::map<std::string, double>& b) {
  std::vector<double> x, y;
  for (const auto& [spec, r] : a) {
    x.push_back(r);
    y.push_back(b.at(spec));
  }
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : NAN;
}

// [lo, hi] of an interval (nulls: unbounded).
std::pair<double, double> Interval(const ordered_json& ci) {
  if (!ci.is_array() || ci.size() != 2) return {-INFINITY, INFINITY};
  return {Num(ci[0], -INFINITY), Num(ci[1], INFINITY)};
}

std::string RatingVerdict(const ordered_json& there, const ordered_json& here,
                          bool anchor) {
  if (anchor) return "(anchor)";
  const auto [lo_t, hi_t] = Interval(there["elo_ci95"]);
  const auto [lo_h, hi_h] = Interval(here["elo_ci95"]);
  if (lo_h > hi_t) return "rises";
  if (hi_h < lo_t) return "falls";
  return "holds";
}

// An encounter's decision from `score_ci95` (from the a side).
std::string Decision(const ordered_json& ci) {
  const auto [lo, hi] = Interval(ci);
  if (lo > 0.5) return "a wins";
  if (hi < 0.5) return "b wins";
  return "open";
}

// An encounter seen from the other side: score and interval mirrored, W and L swapped.
ordered_json Mirrored(const ordered_json& e) {
  ordered_json m = e;
  m["a"] = e["b"];
  m["b"] = e["a"];
  m["wins"] = e["losses"];
  m["losses"] = e["wins"];
  m["score"] = 1.0 - Num(e["score"], NAN);
  const auto [lo, hi] = Interval(e["score_ci95"]);
  m["score_ci95"] = {1.0 - hi, 1.0 - lo};
  return m;
}

std::string Wdl(const ordered_json& e) {
  return fmt::format("{}-{}-{}", e["wins"].get<std::int64_t>(),
                     e["draws"].get<std::int64_t>(), e["losses"].get<std::int64_t>());
}

}  // namespace

std::string ConditionsText(const MatchConfig& match) {
  std::string out;
  for (const MatchConditionChange& c : ChangedMatchConditions(match))
    out += (out.empty() ? "" : ", ") + c.field->key + " = " + c.value;
  return out.empty() ? "the defaults" : out;
}

OtherStandings ReadOtherStandings(const std::string& dir, const std::string& label) {
  OtherStandings o;
  o.label = label;
  const std::string summary_path = (std::filesystem::path(dir) / "summary.json").string();
  const ordered_json s = ReadJson(summary_path, "the run compared with");
  if (!s.is_object() || s.value("kind", "") != "tournament" ||
      !s.contains("tournament") || !s["tournament"].contains("ratings")) {
    throw std::invalid_argument(summary_path +
                                ": not a tournament's summary (compare_with must name a "
                                "tournament run's folder)");
  }
  o.tournament = s["tournament"];
  o.conditions = "unknown (no manifest.json)";
  const std::string manifest = (std::filesystem::path(dir) / "manifest.json").string();
  if (std::filesystem::exists(manifest)) {
    const ordered_json m = ReadJson(manifest, "the run compared with");
    if (m.contains("config") && m["config"].contains("match"))
      o.conditions = ConditionsText(MatchConfigFromJson(m["config"]["match"]));
  }
  return o;
}

void CheckComparable(const OtherStandings& other,
                     const std::vector<std::string>& entrants,
                     const std::string& anchor) {
  std::vector<std::string> theirs;
  for (const auto& r : other.tournament["ratings"]) theirs.push_back(r["spec"]);
  std::vector<std::string> ours = entrants, missing, extra;
  std::sort(theirs.begin(), theirs.end());
  std::sort(ours.begin(), ours.end());
  std::set_difference(ours.begin(), ours.end(), theirs.begin(), theirs.end(),
                      std::back_inserter(missing));
  std::set_difference(theirs.begin(), theirs.end(), ours.begin(), ours.end(),
                      std::back_inserter(extra));
  if (!missing.empty() || !extra.empty()) {
    std::string why;
    for (const std::string& m : missing)
      why += (why.empty() ? "" : "; ") + m + " only here";
    for (const std::string& e : extra)
      why += (why.empty() ? "" : "; ") + e + " only there";
    throw std::invalid_argument("compare_with '" + other.label +
                                "': the runs must have the same entrants: " + why);
  }
  const std::string their_anchor = other.tournament.value("anchor", "");
  if (their_anchor != anchor) {
    throw std::invalid_argument("compare_with '" + other.label +
                                "': the runs must have the same anchor: '" + anchor +
                                "' here, '" + their_anchor + "' there");
  }
}

StandingsComparison CompareStandings(const ordered_json& tournament,
                                     const MatchConfig& match,
                                     const OtherStandings& other) {
  const std::vector<ordered_json> here = Ranked(tournament),
                                  there = Ranked(other.tournament);
  const std::map<std::string, double> rank_here = AverageRanks(here),
                                      rank_there = AverageRanks(there);
  std::map<std::string, ordered_json> there_by_spec;
  for (const ordered_json& r : there) there_by_spec[r["spec"].get<std::string>()] = r;
  const std::string anchor = tournament.value("anchor", "");
  const std::string conditions = ConditionsText(match);

  StandingsComparison out;
  ordered_json& j = out.json;
  j["type"] = "pitchlab_standings_comparison";
  j["compared_with"] = other.label;
  j["conditions"] = {{"here", conditions}, {"there", other.conditions}};
  const double rho = Spearman(rank_there, rank_here);
  j["rank_correlation"] = {{"spearman_rho", rho}, {"entrants", here.size()}};
  ordered_json ratings = ordered_json::array();
  std::vector<std::vector<std::string>> rows;
  for (const ordered_json& h : here) {
    const std::string spec = h["spec"];
    const ordered_json& t = there_by_spec.at(spec);
    const std::string verdict = RatingVerdict(t, h, spec == anchor);
    const double change = Num(h["elo"], NAN) - Num(t["elo"], NAN);
    ratings.push_back({{"spec", spec},
                       {"rank_there", rank_there.at(spec)},
                       {"elo_there", t["elo"]},
                       {"elo_there_ci95", t["elo_ci95"]},
                       {"rank_here", rank_here.at(spec)},
                       {"elo_here", h["elo"]},
                       {"elo_here_ci95", h["elo_ci95"]},
                       {"change", std::isfinite(change) ? ordered_json(change) : nullptr},
                       {"verdict", verdict}});
    const auto elo = [&](const ordered_json& r) {
      return spec == anchor ? std::string("0.00 (anchor)") : WithIntervalOf(r, "elo");
    };
    rows.push_back({"`" + h.value("name", spec) + "`", Rounded(rank_there.at(spec)),
                    elo(t), Rounded(rank_here.at(spec)), elo(h),
                    std::isfinite(change) ? fmt::format("{:+.2f}", change) : "n/a",
                    verdict});
  }
  j["ratings"] = ratings;

  std::map<std::pair<std::string, std::string>, ordered_json> there_enc;
  for (const auto& e : other.tournament["encounters"]) there_enc[{e["a"], e["b"]}] = e;
  ordered_json encounters = ordered_json::array();
  std::vector<std::vector<std::string>> changed;
  std::map<std::string, int> counts;
  for (const auto& e : tournament["encounters"]) {
    const std::string a = e["a"], b = e["b"];
    ordered_json t;
    if (const auto it = there_enc.find({a, b}); it != there_enc.end()) {
      t = it->second;
    } else if (const auto rev = there_enc.find({b, a}); rev != there_enc.end()) {
      t = Mirrored(rev->second);
    } else {
      continue;  // not met there (a gauntlet)
    }
    const std::string was = Decision(t["score_ci95"]), now = Decision(e["score_ci95"]);
    const std::string verdict = was == now                       ? "holds"
                                : was != "open" && now != "open" ? "reversed"
                                : now == "open"                  ? "decided -> open"
                                                                 : "open -> decided";
    ++counts[verdict];
    encounters.push_back({{"a", a},
                          {"b", b},
                          {"score_there", t["score"]},
                          {"score_there_ci95", t["score_ci95"]},
                          {"score_here", e["score"]},
                          {"score_here_ci95", e["score_ci95"]},
                          {"there", was},
                          {"here", now},
                          {"verdict", verdict}});
    if (verdict != "holds") {
      changed.push_back({"`" + e.value("a_name", a) + "`",
                         "`" + e.value("b_name", b) + "`",
                         Wdl(t) + ", " + WithIntervalOf(t, "score"),
                         Wdl(e) + ", " + WithIntervalOf(e, "score"), verdict});
    }
  }
  j["encounters"] = encounters;

  std::string& md = out.markdown;
  md += "## Compared with `" + other.label + "`\n\n";
  md += fmt::format(
      "The same entrants there under {}; here under {}. A rating \"holds\" when the two "
      "95% intervals overlap; an encounter's decision is its score interval above 0.5 "
      "(a wins), below (b wins) or across it (open). Spearman's rank correlation of the "
      "two rankings: {}. comparison.json holds every row.\n\n",
      other.conditions, conditions, Rounded(rho, 3));
  md += MarkdownTable({"entrant", "rank there", "Elo there", "rank here", "Elo here",
                       "change", "verdict"},
                      rows);
  md += fmt::format(
      "\nEncounters: {} hold, {} reversed, {} decided -> open, {} open -> "
      "decided.\n",
      counts["holds"], counts["reversed"], counts["decided -> open"],
      counts["open -> decided"]);
  if (!changed.empty()) {
    md += "\n" + MarkdownTable(
                     {"a", "b", "there: W-D-L, score", "here: W-D-L, score", "verdict"},
                     changed);
  }
  return out;
}

}  // namespace pitchlab
