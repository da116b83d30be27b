#include "experiments/run/replays/replay_selection.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "base/parse_number.h"

namespace pitchlab {
namespace {

constexpr const char* kAllowed =
    "allowed terms: all, none, first:N, jobs:I[,J...], goals, own_goals, fouls, "
    "disallowed, "
    "draws; join with ',' (or) and '+' (and)";

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string::size_type start = 0;
  while (true) {
    const auto pos = s.find(sep, start);
    out.push_back(Trim(s.substr(start, pos == std::string::npos ? pos : pos - start)));
    if (pos == std::string::npos) return out;
    start = pos + 1;
  }
}

[[noreturn]] void Fail(const std::string& text, const std::string& why) {
  throw std::invalid_argument("keep_replays '" + text + "': " + why + "; " + kAllowed);
}

// A non-negative integer written with digits only (no sign), or nullopt.
std::optional<std::int64_t> Count(const std::string& s) {
  const std::optional<std::uint64_t> v = ParseUint64(s);
  if (!v || *v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*v);
}

bool IsCount(const std::string& s) { return Count(s).has_value(); }

ReplaySelection::Term ParseTerm(const std::string& text, const std::string& t) {
  using Kind = ReplaySelection::Kind;
  ReplaySelection::Term term;
  static const std::pair<const char*, Kind> kPlain[] = {
      {"all", Kind::kAll},     {"none", Kind::kNone},
      {"goals", Kind::kGoals}, {"own_goals", Kind::kOwnGoals},
      {"fouls", Kind::kFouls}, {"disallowed", Kind::kDisallowed},
      {"draws", Kind::kDraws}};
  for (const auto& [name, kind] : kPlain) {
    if (t == name) {
      term.kind = kind;
      return term;
    }
  }
  if (t.rfind("first:", 0) == 0) {
    const auto n = Count(t.substr(6));
    if (!n) Fail(text, "'" + t + "' needs a whole number N >= 0 after 'first:'");
    term.kind = Kind::kFirst;
    term.first = *n;
    return term;
  }
  if (t.rfind("jobs:", 0) == 0) {
    const auto n = Count(t.substr(5));
    if (!n)
      Fail(text, "'" + t + "' needs a job index (a whole number >= 0) after 'jobs:'");
    term.kind = Kind::kJobs;
    term.jobs.push_back(*n);
    return term;
  }
  if (t.empty()) Fail(text, "an empty term");
  if (IsCount(t)) Fail(text, "the number '" + t + "' follows no 'jobs:' list");
  Fail(text, "unknown term '" + t + "'");
}

// true / false / unknown (nullopt) for one term; `facts` null = outcome not known yet.
std::optional<bool> Eval(const ReplaySelection::Term& t, std::int64_t index,
                         const GameFacts* facts) {
  using Kind = ReplaySelection::Kind;
  switch (t.kind) {
    case Kind::kAll:
      return true;
    case Kind::kNone:
      return false;
    case Kind::kFirst:
      return index < t.first;
    case Kind::kJobs:
      return std::binary_search(t.jobs.begin(), t.jobs.end(), index);
    default:
      break;
  }
  if (facts == nullptr) return std::nullopt;
  switch (t.kind) {
    case Kind::kGoals:
      return facts->goals > 0;
    case Kind::kOwnGoals:
      return facts->own_goals > 0;
    case Kind::kFouls:
      return facts->fouls > 0;
    case Kind::kDisallowed:
      return facts->disallowed_goals > 0;
    case Kind::kDraws:
      return facts->draw;
    default:
      return false;
  }
}

std::optional<bool> EvalAll(
    const std::vector<std::vector<ReplaySelection::Term>>& alternatives,
    std::int64_t index, const GameFacts* facts) {
  bool unknown_or = false;
  for (const auto& alt : alternatives) {
    bool all_true = true, any_false = false;
    for (const auto& term : alt) {
      const std::optional<bool> v = Eval(term, index, facts);
      if (!v.has_value()) {
        all_true = false;
      } else if (!*v) {
        any_false = true;
        break;
      }
    }
    if (any_false) continue;
    if (all_true) return true;
    unknown_or = true;
  }
  if (unknown_or) return std::nullopt;
  return false;
}

}  // namespace

GameFacts FactsOf(const MatchResult& r) {
  GameFacts f;
  for (const TeamStats& s : r.stats.team) {
    f.own_goals += s.own_goals;
    f.fouls += s.TotalFouls();
    f.disallowed_goals += s.disallowed_goals;
  }
  f.goals = r.score[0] + r.score[1];
  f.draw = r.score[0] == r.score[1];
  f.forfeit = r.forfeit.has_value();
  return f;
}

GameFacts FactsOf(const nlohmann::ordered_json& game) {
  GameFacts f;
  const int home = game.at("score").at(0).get<int>(),
            away = game.at("score").at(1).get<int>();
  for (const char* side : {"home", "away"}) {
    const auto& s = game.at("stats").at(side);
    f.own_goals += s.at("own_goals").get<int>();
    f.fouls += s.at("fouls_total").get<int>();
    f.disallowed_goals += s.at("disallowed_goals").get<int>();
  }
  f.goals = home + away;
  f.draw = home == away;
  f.forfeit = game.contains("forfeit");
  return f;
}

ReplaySelection ReplaySelection::Parse(const std::string& text) {
  ReplaySelection sel;
  if (Trim(text).empty()) return sel;
  for (const std::string& piece : Split(text, ',')) {
    // "jobs:3,17": a bare number continues the jobs: list that ends the previous piece.
    if (IsCount(piece) && !sel.alternatives_.empty() &&
        sel.alternatives_.back().back().kind == Kind::kJobs) {
      sel.alternatives_.back().back().jobs.push_back(*Count(piece));
      continue;
    }
    std::vector<Term> alt;
    for (const std::string& t : Split(piece, '+')) alt.push_back(ParseTerm(text, t));
    sel.alternatives_.push_back(std::move(alt));
  }
  // Canonical form: each alternative holds at most one jobs: term (the intersection of
  // its jobs: terms), sorted and unique, placed last so that text() parses back.
  for (auto& alt : sel.alternatives_) {
    std::vector<Term> rest;
    std::optional<Term> jobs;
    for (Term& t : alt) {
      if (t.kind != Kind::kJobs) {
        rest.push_back(std::move(t));
        continue;
      }
      std::sort(t.jobs.begin(), t.jobs.end());
      t.jobs.erase(std::unique(t.jobs.begin(), t.jobs.end()), t.jobs.end());
      if (!jobs) {
        jobs = std::move(t);
        continue;
      }
      std::vector<std::int64_t> both;
      std::set_intersection(jobs->jobs.begin(), jobs->jobs.end(), t.jobs.begin(),
                            t.jobs.end(), std::back_inserter(both));
      jobs->jobs = std::move(both);
    }
    if (jobs && jobs->jobs.empty()) {
      rest = {Term{}};  // an empty intersection: this alternative selects nothing
    } else if (jobs) {
      rest.push_back(std::move(*jobs));
    }
    alt = std::move(rest);
  }
  return sel;
}

bool ReplaySelection::SelectsNothing() const {
  for (const auto& alt : alternatives_) {
    bool possible = true;
    for (const Term& t : alt) {
      possible &= !(t.kind == Kind::kNone || (t.kind == Kind::kFirst && t.first == 0));
    }
    if (possible) return false;
  }
  return true;
}

bool ReplaySelection::Selects(std::int64_t job_index, const GameFacts& facts) const {
  if (facts.forfeit) return false;
  return EvalAll(alternatives_, job_index, &facts).value_or(false);
}

std::optional<bool> ReplaySelection::SelectsBeforePlay(std::int64_t job_index) const {
  return EvalAll(alternatives_, job_index, nullptr);
}

std::string ReplaySelection::text() const {
  static const char* kNames[] = {"all",       "none",  "first:",     "jobs:", "goals",
                                 "own_goals", "fouls", "disallowed", "draws"};
  std::string out;
  for (const auto& alt : alternatives_) {
    if (!out.empty()) out += ',';
    for (std::size_t i = 0; i < alt.size(); ++i) {
      if (i > 0) out += '+';
      const Term& t = alt[i];
      out += kNames[static_cast<int>(t.kind)];
      if (t.kind == Kind::kFirst) out += std::to_string(t.first);
      for (std::size_t j = 0; j < t.jobs.size(); ++j) {
        out += (j > 0 ? "," : "") + std::to_string(t.jobs[j]);
      }
    }
  }
  return out.empty() ? "none" : out;
}

}  // namespace pitchlab
