#include "experiments/run/play_game.h"

#include <fmt/format.h>

#include <stdexcept>

namespace pitchlab {

PlayedGame PlayGame(const Job& job, bool record_replay) {
  const std::unique_ptr<Strategy> home = job.home->def->Make();
  const std::unique_ptr<Strategy> away = job.away->def->Make();
  Match match(*job.match, *home, *away, job.seed);
  match.RecordReplay(record_replay);
  PlayedGame played;
  played.result = match.Run();
  if (record_replay) played.replay = match.TakeReplay();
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
