// The JSON-lines game stream of a run, which is also its checkpoint.
//
// Line 1 is the header: {"type": "pitchlab_games", "version": 1, "run": {...}} where
// "run" is everything that defines the run's games (entrants, pairs, seed, match
// config...). Every further line is one game, in job order (the batch runner writes in
// order): {"job", "encounter", "pair", "side", "home", "away", "seed", "score",
// "hash", "stats": {"home", "away"}}, and "forfeit": {"team": "home" | "away", "tick",
// "reason"} only for a game a team forfeited (experiments/play/game_outcome.h: it is a
// loss for that team whatever the score).
//
// A forfeit for a time-out (a strategy library that did not answer within its time
// limit, strategies/simurosot/README.md) is the one outcome that depends on the
// machine's speed and load, so it is the one game line that may differ between
// machines; a resume takes the stream's line as it is and never plays that game again.
//
// Reopening a stream whose header matches resumes it: its complete game lines are read
// back one by one (ReadExisting; a torn last line, from a kill mid-write, is cut off)
// and only the missing games are played (experiments/play/game_run.h). A header that
// differs is refused with a message naming the first key that differs, and the file is
// left untouched.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/match.h"
#include "experiments/play/job.h"

namespace pitchlab {

class GameStream {
 public:
  // Opens or creates `path` (its folder must exist): a new file gets the header line; an
  // existing one must have this header (else std::runtime_error naming the first key
  // that differs), its torn end is cut off, and its games are read back in order by
  // ReadExisting.
  GameStream(std::string path, const nlohmann::ordered_json& run);
  ~GameStream();
  GameStream(const GameStream&) = delete;
  GameStream& operator=(const GameStream&) = delete;

  // Games already in the file when it was opened.
  std::int64_t existing_games() const { return existing_; }
  // The next of those games, in file order; false when every one has been read.
  bool ReadExisting(nlohmann::ordered_json* game);
  // Appends one game line and flushes it to the OS.
  void Append(const nlohmann::ordered_json& game);
  const std::string& path() const { return path_; }

 private:
  void ScanExisting(const nlohmann::ordered_json& header);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::int64_t existing_ = 0;
  std::int64_t read_ = 0;
  std::int64_t header_bytes_ = 0;
  std::unique_ptr<std::ifstream> reader_;
};

// The JSON line of a played game.
nlohmann::ordered_json GameJson(const Job& job, const MatchResult& result);

// A key path where `a` and `b` first differ ("run.pairs", "run.resolved[2]"), or ""
// when equal. (A refused resume also says how two differing specs differ: which
// parameter, or which SimuroSot library file changed.)
std::string FirstDifference(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
                            const std::string& prefix = "");

}  // namespace pitchlab
