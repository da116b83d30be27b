#include "experiments/run/replays/replay_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "engine/match_config_json.h"
#include "engine/replay_diff.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"

namespace pitchlab {
namespace {

// `build()` with `what` in front of its error.
template <typename Build>
auto Rebuilt(const std::string& what, Build build) {
  try {
    return build();
  } catch (const std::exception& e) {
    throw std::invalid_argument("cannot re-simulate the replay: its " + what + ": " +
                                e.what());
  }
}

}  // namespace

Replay Resimulate(const Replay& replay) {
  const ReplayHeader& h = replay.header;
  const MatchConfig config =
      Rebuilt("config_json", [&] { return MatchConfigFromJson(h.config_json); });
  if (config.decision_hz != h.decision_hz || config.half_duration != h.half_duration) {
    throw std::invalid_argument(fmt::format(
        "cannot re-simulate the replay: its header says {} Hz and {} s halves, its "
        "config_json {} Hz and {} s",
        h.decision_hz, h.half_duration, config.decision_hz, config.half_duration));
  }
  Job job;
  job.home = Rebuilt("home team '" + h.home_name + "'",
                     [&] { return MakeEntrant(h.home_name); });
  job.away = Rebuilt("away team '" + h.away_name + "'",
                     [&] { return MakeEntrant(h.away_name); });
  job.match = std::make_shared<const MatchConfig>(config);
  job.seed = h.seed;
  return *PlayGame(job, /*record_replay=*/true).replay;
}

std::optional<std::string> FirstDifference(const Replay& a, const Replay& b) {
  // Only what both hold: an older file lacks some fields (a version 3 file the
  // velocities, versions 1 and 2 the call's rule and restart too).
  const std::uint32_t version = std::min(a.version, b.version);
  if (const std::optional<TickDifference> d =
          FirstTickDifference(Quantised(a.ticks, version), Quantised(b.ticks, version))) {
    if (d->field == "tick count") {
      return fmt::format("tick count: {} vs {}", d->first, d->second);
    }
    return fmt::format("tick {}, {}: {} vs {}", d->tick, d->field, d->first, d->second);
  }
  if (a.match_hash != b.match_hash) {
    return fmt::format("match hash: {:016x} vs {:016x}", a.match_hash, b.match_hash);
  }
  return std::nullopt;
}

}  // namespace pitchlab
