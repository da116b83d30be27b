// Verifying a run from its game stream, as fishtest verifies its workers: every record
// is checked (checksum, fields, job numbers: stream_reader.h, read to the end so that
// every bad line is reported), every game line against the schedule its header defines
// (stream_schedule.h: the game of its job number, with that game's teams and seed; no
// game beyond the schedule, none missing from a finished run) -- for a run whose games
// decide the next ones (a tuning run), the schedule its loop asks for when fed the
// stream's own games (stream_replay.h) --, and K games chosen from
// the run's seed are played again from their own lines (the teams' specs, the seed, the
// run's match config from the header) and must give the same line: hash, score and
// every statistic. `pitchlab verify DIR` runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/run/stream/stream_replay.h"
#include "experiments/run/stream/stream_schedule.h"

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
  // The schedule the header defines (null, or nullopt from it: a run without a fixed
  // schedule, such as a tuning run's).
  StreamScheduleOf schedule_of;
  // For a header without a fixed schedule: the run followed through its stream, its
  // loop fed the recorded games (stream_replay.h). Null, or nullopt from it: only the
  // lines themselves are checked.
  StreamReplayOf replay_of;
  // The run is finished (its folder has a manifest): every game of its schedule must be
  // in the stream, unless the run may end early.
  bool finished = false;
};

struct VerifyReport {
  std::int64_t games = 0;               // good game lines in the stream
  std::uint64_t seed = 0;               // the seed the games were chosen with
  std::vector<std::int64_t> replayed;   // job numbers played again, ascending
  std::int64_t replays_checked = 0;     // kept replay files read and matched
  bool schedule_checked = false;        // every line checked against the schedule
  std::int64_t schedule_games = 0;      // the games of the schedule (when checked)
  bool schedule_may_end_early = false;  // an SPRT's: its stream may be a prefix
  // The schedule is the one the run's loop asked for, fed the stream's games (a tuning
  // run's: replay_of); schedule_games is then the games it asked for and got.
  bool schedule_replayed = false;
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
