// Verifying a run from its game stream, as fishtest verifies its workers: every record
// is checked (checksum, fields, job numbers: stream_reader.h), and K games chosen from
// the run's seed are played again from their own lines (the teams' specs, the seed, the
// run's match config from the header) and must give the same line: hash, score and
// every statistic. `pitchlab verify DIR` runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pitchlab {

struct VerifyOptions {
  std::int64_t games = 8;  // how many games to play again (all when there are fewer)
  // The seed that chooses them; default the run's seed (run.seed in the header).
  std::optional<std::uint64_t> seed;
  int threads = 0;  // 0 = all cores
  // The run's kept replays (kept_replays_check.h) to check too; "" = none.
  std::string replay_dir;
  // The folder the run read its specs' relative paths from (a lib= file; its config's
  // folder, the manifest's "specs_folder"); "" = the current directory.
  std::string specs_dir;
};

struct VerifyReport {
  std::int64_t games = 0;              // good game lines in the stream
  std::uint64_t seed = 0;              // the seed the games were chosen with
  std::vector<std::int64_t> replayed;  // job numbers played again, ascending
  std::int64_t replays_checked = 0;    // kept replay files read and matched
  std::vector<std::string> problems;  // each damaged record or mismatch, "FILE:LINE: ..."
  std::vector<std::string> notes;     // differences not counted (time-out forfeits)
  bool ok() const { return problems.empty(); }
};

// Verifies the stream at `path` (a games.jsonl). Throws std::runtime_error when it cannot
// be read or has no pitchlab header; everything else wrong is in the report's problems.
VerifyReport VerifyStream(const std::string& path, const VerifyOptions& options);

// `count` distinct numbers from [0, n), ascending, a pure function of `seed` (Floyd's
// sampling on pitchlab::Rng); every number when count >= n.
std::vector<std::int64_t> ChooseGames(std::int64_t n, std::int64_t count,
                                      std::uint64_t seed);

}  // namespace pitchlab
