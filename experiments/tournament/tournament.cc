#include "experiments/tournament/tournament.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/csv.h"
#include "engine/match_config_json.h"
#include "experiments/run/game_run.h"
#include "experiments/stats/ratings.h"
#include "experiments/tournament/standings.h"
#include "strategies/core/display_name.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json RatingsJson(const TournamentResult& r, const std::string& anchor) {
  std::vector<stats::Encounter> enc;
  for (std::size_t e = 0; e < r.encounters.size(); ++e) {
    const stats::Trinomial& g = r.tallies[e].games();
    if (g.Games() == 0) continue;
    enc.push_back({r.encounters[e].a, r.encounters[e].b, g.wins, g.draws, g.losses});
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (enc.empty()) return out;
  stats::RatingOptions options;
  stats::RatingsResult fit;
  try {
    fit = stats::FitRatings(r.entrants, enc, anchor, options);
  } catch (const std::invalid_argument&) {
    // A perfect score has no finite maximum-likelihood rating: add one virtual draw per
    // encounter (BayesElo's prior) and say so.
    options.prior_draws = 1.0;
    fit = stats::FitRatings(r.entrants, enc, anchor, options);
  }
  for (std::size_t i = 0; i < fit.ratings.size(); ++i) {
    nlohmann::ordered_json j;
    j["spec"] = r.entrants[i];
    if (r.names[i] != r.entrants[i]) j["name"] = r.names[i];
    j["elo"] = fit.ratings[i].elo;
    j["elo_ci95"] = {fit.ratings[i].elo_ci95.lo, fit.ratings[i].elo_ci95.hi};
    j["points"] = fit.ratings[i].points;
    j["games"] = fit.ratings[i].games;
    if (options.prior_draws > 0) j["prior_draws"] = options.prior_draws;
    out.push_back(j);
  }
  return out;
}

}  // namespace

namespace {

void CheckDef(const TournamentDef& def, const RunContext& run) {
  if (def.entrants.size() < 2) {
    throw std::invalid_argument("tournament: needs at least two entrants; got " +
                                std::to_string(def.entrants.size()));
  }
  if (run.pairs < 1)
    throw std::invalid_argument("tournament: --pairs must be at least 1");
  ValidateMatchConfig(run.match);
  const std::string anchor = def.anchor.empty() ? def.entrants.back() : def.anchor;
  if (std::find(def.entrants.begin(), def.entrants.end(), anchor) == def.entrants.end()) {
    throw std::invalid_argument("tournament: anchor '" + anchor + "' is not an entrant");
  }
}

// Everything that defines the games: the stream's header.
nlohmann::ordered_json RunJson(const TournamentDef& def, const RunContext& ctx,
                               const std::vector<EntrantPtr>& entrants) {
  nlohmann::ordered_json resolved = nlohmann::ordered_json::array();
  for (const EntrantPtr& e : entrants) resolved.push_back(e->def->resolved);
  nlohmann::ordered_json run;
  run["kind"] = def.gauntlet ? "gauntlet" : "round_robin";
  nlohmann::ordered_json specs = nlohmann::ordered_json::array();
  for (const EntrantPtr& e : entrants) specs.push_back(e->spec);  // without name=
  run["entrants"] = specs;
  run["resolved"] = resolved;
  run["candidates"] = def.gauntlet ? def.candidates : 0;
  run["pairs"] = ctx.pairs;
  run["seed"] = ctx.seed;
  run["match"] = nlohmann::ordered_json::parse(MatchConfigJson(ctx.match));
  return run;
}

}  // namespace

TournamentResult RunTournament(const TournamentDef& def, const RunContext& run) {
  CheckDef(def, run);
  const std::vector<EntrantPtr> entrants = MakeEntrants(def.entrants, run.base_dir);
  if (const std::string e = DuplicateEntrantError(entrants); !e.empty()) {
    throw std::invalid_argument("tournament: " + e);  // before any game
  }
  TournamentResult r;
  for (std::size_t i = 0; i < entrants.size(); ++i) {
    r.entrants.push_back(entrants[i]->spec);  // the game's spec, without name=
    r.names.push_back(DisplayName(def.entrants[i]));
  }
  r.encounters = def.gauntlet
                     ? Gauntlet(static_cast<int>(def.entrants.size()), def.candidates)
                     : RoundRobin(static_cast<int>(def.entrants.size()));
  r.tallies.resize(r.encounters.size());
  const Schedule schedule(entrants, r.encounters, run.pairs, run.seed,
                          std::make_shared<const MatchConfig>(run.match));

  auto standings = [&] { return StandingsText(r.names, r.encounters, r.tallies); };
  const GamesPlayed g = PlaySchedule(
      schedule, RunJson(def, run, entrants),
      run.RunnerOptions({"pairs"}, {"entrants", "resolved"}), run.progress, "tournament",
      [&](const Job& job, const nlohmann::ordered_json& game) {
        r.tallies[job.encounter].Add(job, game);
        const EncounterDef& e = r.encounters[static_cast<std::size_t>(job.encounter)];
        r.forfeits.Add(job, game, job.side == 0 ? e.a : e.b, job.side == 0 ? e.b : e.a);
        return true;
      },
      standings);
  r.games_played = g.played;
  r.games_resumed = g.resumed;
  r.replays_kept = g.replays_selected;

  nlohmann::ordered_json encounters = nlohmann::ordered_json::array();
  for (std::size_t e = 0; e < r.encounters.size(); ++e) {
    const int a = r.encounters[e].a, b = r.encounters[e].b;
    nlohmann::ordered_json j = EncounterJson(r.entrants[a], r.entrants[b], r.tallies[e]);
    if (r.names[a] != r.entrants[a] || r.names[b] != r.entrants[b]) {
      nlohmann::ordered_json named;  // the names right after the specs
      for (auto it = j.begin(); it != j.end(); ++it) {
        named[it.key()] = it.value();
        if (it.key() == "b") {
          named["a_name"] = r.names[a];
          named["b_name"] = r.names[b];
        }
      }
      j = named;
    }
    encounters.push_back(j);
  }
  const std::string anchor =
      WithoutDisplayName(def.anchor.empty() ? def.entrants.back() : def.anchor);
  r.summary["encounters"] = encounters;
  r.summary["ratings"] = RatingsJson(r, anchor);
  r.summary["anchor"] = anchor;
  r.summary["pairs_per_encounter"] = run.pairs;
  r.summary["minutes"] = run.match.half_duration / 30.0;
  r.summary["seed"] = run.seed;
  if (!r.forfeits.empty()) r.summary["forfeits"] = r.forfeits.Json(r.entrants);
  return r;
}

namespace {

// W-D-L of entrant i against entrant j, from i's side.
stats::Trinomial Versus(const TournamentResult& r, int i, int j, bool* played) {
  for (std::size_t e = 0; e < r.encounters.size(); ++e) {
    const stats::Trinomial& g = r.tallies[e].games();
    if (r.encounters[e].a == i && r.encounters[e].b == j) {
      *played = true;
      return g;
    }
    if (r.encounters[e].a == j && r.encounters[e].b == i) {
      *played = true;
      return {g.losses, g.draws, g.wins};
    }
  }
  *played = false;
  return {};
}

}  // namespace

std::string CrosstableCsv(const TournamentResult& r) {
  const int n = static_cast<int>(r.entrants.size());
  std::string out = "entrant,opponent,wins,draws,losses,points,games\n";
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      bool played = false;
      const stats::Trinomial t = i == j ? stats::Trinomial{} : Versus(r, i, j, &played);
      if (!played) continue;
      out += CsvField(r.names[i]) + ',' + CsvField(r.names[j]) +
             fmt::format(",{},{},{},{},{}\n", t.wins, t.draws, t.losses,
                         CsvNumber(t.wins + 0.5 * t.draws), t.Games());
    }
  }
  return out;
}

std::string AnchorName(const nlohmann::ordered_json& summary) {
  const std::string anchor = summary.value("anchor", std::string());
  for (const auto& r : summary.value("ratings", nlohmann::ordered_json::array())) {
    if (r.value("spec", std::string()) == anchor) return r.value("name", anchor);
  }
  return anchor;
}

std::string TournamentTable(const TournamentResult& r) {
  const int n = static_cast<int>(r.entrants.size());
  std::string out = "Crosstable (W-D-L of the row entrant; points)\n";
  for (int i = 0; i < n; ++i) {
    out += fmt::format(
        "  [{}] {}\n", i + 1,
        r.names[i] == r.entrants[i] ? r.entrants[i] : r.names[i] + " = " + r.entrants[i]);
  }
  out += fmt::format("  {:>5}", "");
  for (int j = 0; j < n; ++j) out += fmt::format(" {:>14}", fmt::format("[{}]", j + 1));
  out += "\n";
  for (int i = 0; i < n; ++i) {
    out += fmt::format("  {:>5}", fmt::format("[{}]", i + 1));
    for (int j = 0; j < n; ++j) {
      bool played = false;
      const stats::Trinomial t = i == j ? stats::Trinomial{} : Versus(r, i, j, &played);
      out += played
                 ? fmt::format(" {:>14}", fmt::format("{}-{}-{} {:g}", t.wins, t.draws,
                                                      t.losses, t.wins + 0.5 * t.draws))
                 : fmt::format(" {:>14}", "·");
    }
    out += "\n";
  }
  out += "\nStandings (maximum-likelihood Elo, anchored on " + AnchorName(r.summary) +
         " = 0)\n";
  std::vector<const nlohmann::ordered_json*> ratings;
  for (const auto& j : r.summary["ratings"]) ratings.push_back(&j);
  std::stable_sort(ratings.begin(), ratings.end(), [](const auto* a, const auto* b) {
    return (*a)["elo"].template get<double>() > (*b)["elo"].template get<double>();
  });
  // Each entrant by its name= (else its spec), shortened in the middle to 40 columns
  // unless that would make two look alike (the column widens instead).
  std::vector<std::string> names;
  for (const auto* j : ratings) {
    names.push_back(j->value("name", (*j)["spec"].get<std::string>()));
  }
  const std::vector<std::string> labels = DistinctLabels(names, 40);
  std::size_t width = 40;
  for (const std::string& l : labels) width = std::max(width, l.size());
  int rank = 1;
  for (std::size_t k = 0; k < ratings.size(); ++k) {
    const auto* j = ratings[k];
    const double elo = (*j)["elo"].get<double>();
    out += fmt::format("  {:>2}. {:<{}} {:>8.1f}  [{:.1f}, {:.1f}]  {:g}/{} points\n",
                       rank++, labels[k], width, elo, (*j)["elo_ci95"][0].get<double>(),
                       (*j)["elo_ci95"][1].get<double>(), (*j)["points"].get<double>(),
                       (*j)["games"].get<std::int64_t>());
  }
  if (!r.forfeits.empty()) out += "\n" + r.forfeits.Text(r.entrants);
  return out;
}

}  // namespace pitchlab
