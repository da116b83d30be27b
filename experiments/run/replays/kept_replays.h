// Keeping the replays of selected games (experiments/run/replays/replay_selection.h).
//
// A kept replay is DIR/job-<index>.pitchreplay, in the binary format of engine/replay.h.
// Since a game is a pure function of (match config, specs, seed), a game selected by
// its outcome is simply played again with recording on; the re-play's match hash must
// equal the first play's (else std::logic_error: determinism is broken), so the kept
// replay is provably the game whose line is in games.jsonl.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/replay.h"
#include "experiments/run/job.h"
#include "experiments/run/replays/replay_selection.h"

namespace pitchlab {

// DIR/job-<index>.pitchreplay
std::string KeptReplayPath(const std::string& dir, std::int64_t job_index);

// Plays `job` with recording on and writes its replay to KeptReplayPath(dir, job.index)
// (creating `dir`). Throws std::logic_error when the re-play's hash is not
// `expected_hash`, std::runtime_error when the file cannot be written.
void WriteKeptReplay(const Job& job, std::uint64_t expected_hash, const std::string& dir);
// Writes an already recorded replay of `job` (same checks on its hash).
void WriteKeptReplay(const Replay& replay, const Job& job, std::uint64_t expected_hash,
                     const std::string& dir);

// For games already in a stream (a resumed run, perhaps with another selection): the
// selected games among them whose replay file is missing. Call with each game line in
// order; then Write() re-plays them on `threads` workers (0 = all cores).
class MissingReplays {
 public:
  MissingReplays(const ReplaySelection& selection, std::string dir)
      : selection_(selection), dir_(std::move(dir)) {}
  void Visit(const Job& job, const nlohmann::ordered_json& game);
  std::size_t size() const { return jobs_.size(); }
  void Write(int threads) const;

 private:
  ReplaySelection selection_;
  std::string dir_;
  std::vector<std::pair<Job, std::uint64_t>> jobs_;  // job and its hash in the stream
};

// The hash field of a game line ("hash": 16 hex digits) as a number.
std::uint64_t GameHash(const nlohmann::ordered_json& game);

}  // namespace pitchlab
