#include "experiments/check/strategy_check.h"

#include <fmt/format.h>

#include <array>
#include <memory>
#include <set>
#include <stdexcept>

#include "engine/match.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/job.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

// What the checked team did over all the games.
struct Tally {
  int games = 0;
  std::int64_t ticks = 0;
  int goals_for = 0, goals_against = 0, fouls = 0;
  std::array<int, static_cast<int>(FoulKind::kCount)> fouls_by_kind{};
  std::array<double, kRobotsPerTeam> distance{};
  std::int64_t violations = 0;
  std::string first_violation;
  std::vector<std::string> forfeits;
  std::vector<std::uint64_t> hashes;  // in game order
};

MatchConfig ConfigOf(const CheckOptions& o) {
  MatchConfig c;
  c.half_duration = o.minutes * 30.0;
  return c;
}

// Adds game `game` (0-based) of entrant 0, played as `job` (entrant 0 at home on side 0).
void Add(const Job& job, const PlayedGame& played, int game, Tally* t) {
  const MatchResult& r = played.result;
  const int us = job.side == 0 ? kHome : kAway;
  const TeamAudit& ours = played.audit->at(us);
  ++t->games;
  t->ticks += ours.ticks;
  t->goals_for += r.score[us];
  t->goals_against += r.score[1 - us];
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    t->fouls_by_kind[k] += r.stats.team[us].fouls[k];
    t->fouls += r.stats.team[us].fouls[k];
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) t->distance[i] += ours.distance[i];
  if (ours.violations > 0 && t->violations == 0)
    t->first_violation = ours.first_violation;
  t->violations += ours.violations;
  if (r.forfeit && r.forfeit->team == us) {
    t->forfeits.push_back(fmt::format("game {} at tick {}: {}", game + 1, r.forfeit->tick,
                                      r.forfeit->reason));
  }
  t->hashes.push_back(r.hash);
}

// Every game on the runner: the checked team's games 0 .. G-1, the reference's, and the
// checked team's game 0 once more (the same seed must play the same game).
struct Played {
  Tally checked, reference;
  std::uint64_t again_hash = 0;
};

Played PlayAll(const CheckOptions& o, const EntrantPtr& checked,
               const EntrantPtr& reference, const EntrantPtr& opponent) {
  const auto config = std::make_shared<const MatchConfig>(ConfigOf(o));
  const std::int64_t games = o.games, pairs = (games + 1) / 2;
  const Schedule ours({checked, opponent}, RoundRobin(2), pairs, o.seed, config);
  const Schedule theirs({reference, opponent}, RoundRobin(2), pairs, o.seed, config);
  auto job_at = [&](std::int64_t i) {
    Job job = i < games ? ours.At(i) : i < 2 * games ? theirs.At(i - games) : ours.At(0);
    job.audit = true;
    return job;
  };
  Played out;
  std::int64_t i = 0;
  RunBatch(2 * games + 1, job_at, BatchOptions{},
           [&](const Job& job, const PlayedGame& game) {
             if (i < games) {
               Add(job, game, static_cast<int>(i), &out.checked);
             } else if (i < 2 * games) {
               Add(job, game, static_cast<int>(i - games), &out.reference);
             } else {
               out.again_hash = game.result.hash;
             }
             ++i;
             return true;
           });
  return out;
}

void CheckLabels(const LabelSet& labels, CheckReport* r) {
  for (const auto* names : {&labels.modes, &labels.roles}) {
    std::set<std::string> seen;
    for (const std::string& n : *names) {
      if (n.empty() || !seen.insert(n).second) {
        r->failures.push_back(
            fmt::format("label name '{}' is empty or declared twice", n));
      }
    }
  }
}

std::string Conformance(const Tally& t, std::uint64_t again_hash, const LabelSet& labels,
                        CheckReport* r) {
  const std::uint64_t first_hash = t.hashes.front();
  const bool same = again_hash == first_hash;
  if (t.violations > 0) {
    r->failures.push_back(
        fmt::format("{} command(s) out of bounds or mislabelled; first: {}", t.violations,
                    t.first_violation));
  }
  if (!same)
    r->failures.push_back("game 1 played again with the same seed ended differently");
  for (const std::string& f : t.forfeits) r->failures.push_back("forfeit in " + f);
  CheckLabels(labels, r);
  return fmt::format(
      "conformance\n"
      "  commands finite, within the wheel limit, labels declared  {} ({} ticks)\n"
      "  labels                                                   {} mode(s), {} "
      "role(s)\n"
      "  the same seed plays the same game (game 1 twice)         {} (hash {:016x})\n"
      "  forfeits                                                 {}\n",
      t.violations == 0 ? "ok" : "FAILED", t.ticks, labels.modes.size(),
      labels.roles.size(), same ? "ok" : "FAILED", first_hash,
      t.forfeits.empty() ? "none" : "FAILED");
}

std::string MatchReport(const CheckOptions& o, const Tally& t, const Tally& ref,
                        CheckReport* r) {
  const double n = t.games, rn = ref.games;
  r->fouls_per_game = t.fouls / n;
  r->reference_fouls_per_game = ref.fouls / rn;
  std::string out = fmt::format(
      "match report (per game; {} in the same games in brackets)\n"
      "  goals for / against   {:.2f} / {:.2f}   ({:.2f} / {:.2f})\n"
      "  fouls                 {:.2f}   ({:.2f})\n",
      o.reference, t.goals_for / n, t.goals_against / n, ref.goals_for / rn,
      ref.goals_against / rn, r->fouls_per_game, r->reference_fouls_per_game);
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    out += fmt::format("    {:<24}  {:.2f}   ({:.2f})\n",
                       FoulKindName(static_cast<FoulKind>(k)), t.fouls_by_kind[k] / n,
                       ref.fouls_by_kind[k] / rn);
  }
  out += "  distance moved (m)   ";
  for (int i = 0; i < kRobotsPerTeam; ++i)
    out += fmt::format(" r{} {:.1f}", i, t.distance[i] / n);
  out += "\n";
  if (r->fouls_per_game > kFoulFactor * r->reference_fouls_per_game &&
      r->fouls_per_game > r->reference_fouls_per_game + kFoulMargin) {
    r->warnings.push_back(fmt::format(
        "{:.1f} fouls per game, far above {}'s {:.1f}: every foul gives the opponent a "
        "restart (penalty or goal kick); see the fouls by kind above",
        r->fouls_per_game, o.reference, r->reference_fouls_per_game));
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (t.distance[i] < kStillDistance) {
      r->warnings.push_back(fmt::format("robot {} never moves ({:.2f} m in {} game(s))",
                                        i, t.distance[i], t.games));
    }
  }
  return out;
}

}  // namespace

CheckReport CheckStrategy(const CheckOptions& o) {
  if (o.games < 1) throw std::invalid_argument("--games: must be at least 1");
  if (!(o.minutes > 0)) throw std::invalid_argument("--minutes: must be positive");
  const EntrantPtr checked = MakeEntrant(o.spec);
  const EntrantPtr reference = MakeEntrant(o.reference);
  const EntrantPtr opponent = MakeEntrant(o.opponent);
  const StrategyDef& def = *checked->def;
  const Played played = PlayAll(o, checked, reference, opponent);
  const Tally& t = played.checked;
  CheckReport r;
  r.text = fmt::format("check {}: {} game(s) of {} min against {}, seed {}\n",
                       def.canonical, o.games, o.minutes, o.opponent, o.seed);
  r.text += fmt::format(
      "  (the games of `pitchlab match --home '{}' --away '{}' --games {} --minutes {} "
      "--seed {}`, in order)\n",
      o.spec, o.opponent, o.games, o.minutes, o.seed);
  r.text += Conformance(t, played.again_hash, def.Make()->Labels(), &r);
  r.text += MatchReport(o, t, played.reference, &r);
  for (const std::string& f : r.failures) r.text += "FAIL: " + f + "\n";
  for (const std::string& w : r.warnings) r.text += "warning: " + w + "\n";
  r.text += fmt::format("result: {} ({} failure(s), {} warning(s))\n",
                        r.failures.empty() ? "passed" : "FAILED", r.failures.size(),
                        r.warnings.size());
  r.hashes = t.hashes;
  r.reference_hashes = played.reference.hashes;
  return r;
}

}  // namespace pitchlab
