#include "experiments/run/replays/checked_replay.h"

#include <iostream>
#include <stdexcept>

#include "experiments/run/replays/replay_check.h"

namespace pitchlab {

Replay ReadCheckedReplay(const std::string& path, bool verify) {
  Replay replay = ReadReplay(path);
  if (replay.version < 2 && !verify) {
    throw std::runtime_error(
        "replay file '" + path + "': a version-" + std::to_string(replay.version) +
        " replay, written before replays carried a checksum, so damage to it cannot be "
        "told from data; add --verify to play it again from its header and use it only "
        "if every tick and the match hash agree");
  }
  if (!verify) return replay;
  const Replay again = Resimulate(replay);
  if (const auto diff = FirstDifference(replay, again)) {
    throw std::runtime_error("replay file '" + path +
                             "' is not the match its header describes: played again, it "
                             "differs at " +
                             *diff);
  }
  std::cerr << "verified: '" << path << "' played again from its header gives the same "
            << replay.ticks.size() << " ticks and match hash\n";
  return replay;
}

}  // namespace pitchlab
