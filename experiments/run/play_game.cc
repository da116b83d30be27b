#include "experiments/run/play_game.h"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>

#include "strategies/core/audited_team.h"

namespace pitchlab {
namespace {

TeamAudit AuditOf(const AuditedTeam& team) {
  TeamAudit a;
  a.ticks = team.ticks();
  a.moving_robot_ticks = team.moving_robot_ticks();
  for (int i = 0; i < kRobotsPerTeam; ++i) a.distance[i] = team.distance(i);
  a.violations = team.violations();
  a.first_violation = team.first_violation();
  return a;
}

}  // namespace

PlayedGame PlayGame(const Job& job, bool record_replay) {
  std::unique_ptr<Team> home = job.home->def->Make();
  std::unique_ptr<Team> away = job.away->def->Make();
  AuditedTeam* audited[kTeams] = {nullptr, nullptr};
  if (job.audit) {
    auto h = std::make_unique<AuditedTeam>(std::move(home));
    auto a = std::make_unique<AuditedTeam>(std::move(away));
    audited[kHome] = h.get();
    audited[kAway] = a.get();
    home = std::move(h);
    away = std::move(a);
  }
  Match match(*job.match, *home, *away, job.seed);
  match.RecordReplay(record_replay);
  if (job.start != nullptr) {
    match.StartFrom(StartState(*job.start, *job.match, match.world()),
                    job.start->kickoff_team);
  }
  PlayedGame played;
  if (job.tick_limit > 0) {
    for (std::int64_t i = 0; i < job.tick_limit && match.Step(); ++i) {
    }
    played.result = match.Result();
  } else {
    played.result = match.Run();
  }
  if (record_replay) played.replay = match.TakeReplay();
  if (job.audit) played.audit = {AuditOf(*audited[kHome]), AuditOf(*audited[kAway])};
  return played;
}

Replay RecordGame(const Job& job, std::uint64_t expected_hash) {
  Replay replay = *PlayGame(job, true).replay;
  if (replay.match_hash != expected_hash) {
    throw std::logic_error(fmt::format(
        "job {} ({} vs {}, seed {}): played again, its match hash is {:016x}, not the "
        "game's {:016x}; the game is not reproducible (a determinism bug)",
        job.index, job.home_spec(), job.away_spec(), job.seed, replay.match_hash,
        expected_hash));
  }
  return replay;
}

}  // namespace pitchlab
