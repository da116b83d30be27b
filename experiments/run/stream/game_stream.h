// The JSON-lines game stream of a run, which is also its checkpoint.
//
// Line 1 is the header: {"type": "pitchlab_games", "version": 2, "run": {...}} where
// "run" is everything that defines the run's games (entrants, pairs, seed, match
// config...). Every further line is one game, in job order (the batch runner writes in
// order): {"job", "encounter", "pair", "side", "home", "away", "seed", "score",
// "hash", "stats": {"home", "away"}}, and "forfeit": {"team": "home" | "away", "tick",
// "reason"} only for a game a team forfeited (experiments/run/game_outcome.h: it is a
// loss for that team whatever the score). Every line, the header too, ends with its
// checksum, "crc" (stream_record.h), so any change to a line is detected.
//
// A forfeit for a time-out (a strategy library that did not answer within its time
// limit, strategies/foreign/simurosot/README.md) is the one outcome that depends on the
// machine's speed and load, so it is the one game line that may differ between
// machines; a resume takes the stream's line as it is and never plays that game again
// (and `pitchlab verify` notes such a difference without counting it).
//
// Reopening a stream whose header matches resumes it: its game lines are read back and
// checked one by one (stream_reader.h: checksum, every field, the job numbers) and only
// the missing games are played (experiments/run/game_run.h). Reading stops at the
// first line that fails: the lines before it are kept, the file is cut there and
// recovery() says so ("FILE:LINE: bad checksum ...; the 49 games before it are kept,
// the rest are played again"); what was cut off is first copied to
// games.jsonl.cut-at-line-N (nothing once written is lost), unless it is only a torn
// last line (a kill mid-write, the usual case). A header that differs is refused with a
// message naming every key that differs with both values (for two specs, the parameter
// or the library file that changed), saying which growth alone would extend the run and
// what to do (another --out, or delete the file), and so is a version-1 stream (no
// checksums); the file is then left untouched. A file holding nothing but the start of
// this run's header (a disk full while creating it) is started over.
//
// A folder that holds only the compressed stream, PATH.gz (a committed result's:
// stream_gzip.h), is resumed from it: its content is written to PATH first (the .gz is
// left as it is) and read back as above. A compressed file at PATH itself is refused.
//
// Games beyond the run: a stream holding more games than the run asks for (a
// well-sealed line after its schedule's last game: another run's data) is refused
// (GameRun::CheckNoGamesBeyond), as fastchess and fishtest refuse to resume onto
// foreign data; the file is left untouched.
//
// Extending a run: a header that differs only in `growable` keys of "run" (the pairs of
// a pair-major schedule, whose earlier games keep their job numbers and seeds) that
// have grown is the same run made larger. Its game lines are kept, its header line is
// replaced by this run's (the file is rewritten atomically), and only the missing games
// are played: the stream then holds exactly what a fresh run of the larger config
// writes. A growable key that shrank is refused like any other difference.
//
// Extending a run with entrants: an `appendable` list of "run" (the entrants and their
// resolved texts) whose stored entries are the first ones of this run's is the same run
// with entrants added at the end. Its games keep their seeds (job.h) but not their
// places, so they are moved to PATH.extending and the stream starts over with this
// run's header; GameRun writes each of them again where this run's order reaches it and
// plays only the new encounters' games (reusable_games.h). An entrant inserted
// elsewhere, removed or changed is refused like any other difference.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/match.h"
#include "experiments/run/job.h"
#include "experiments/run/stream/reusable_games.h"
#include "experiments/run/stream/stream_reader.h"

namespace pitchlab {

class GameStream {
 public:
  // Opens or creates `path` (its folder must exist; the caller holds its lock): a new
  // file gets the header line (written atomically); an existing one must have this
  // header (else std::runtime_error naming every key that differs), its games are
  // checked, its bad end is cut off, and its games are read back in order by
  // ReadExisting.
  // `before_start_over` runs when a run extended with entrants has moved its games to the
  // side file, just before the stream starts over (GameRun removes the kept replays
  // named by the old job numbers there, so a kill at any point leaves none behind).
  GameStream(std::string path, const nlohmann::ordered_json& run,
             std::vector<std::string> growable = {},
             std::vector<std::string> appendable = {},
             std::function<void()> before_start_over = {});
  ~GameStream();
  GameStream(const GameStream&) = delete;
  GameStream& operator=(const GameStream&) = delete;

  // Games already in the file when it was opened (the good ones).
  std::int64_t existing_games() const { return existing_; }
  // Of those, the ones ReadExisting has returned.
  std::int64_t read_games() const { return read_; }
  // The compressed stream the file was written from when it was opened ("" if none).
  const std::string& from_compressed() const { return from_compressed_; }
  // What was cut off the end of the file when it was opened, "" when nothing was.
  const std::string& recovery() const { return recovery_; }
  // What the run was extended from ("pairs 2 -> 4", "entrants 3 -> 4"), "" when it was
  // not.
  const std::string& extended() const { return extended_; }
  // The stored games of a run extended with entrants that the stream has not taken back
  // yet (PATH.extending); null when there are none.
  ReusableGames* reusable() { return reusable_.get(); }
  // True when this open moved the stored games aside and started the stream over (their
  // job numbers, and so the names of their kept replays, are no longer theirs).
  bool renumbered() const { return renumbered_; }
  // The next of those games (without its "crc"), in file order; false when every one
  // has been read.
  bool ReadExisting(nlohmann::ordered_json* game);
  // Cuts the file before the game ReadExisting returned last: an extended run whose
  // games from there on are not the stored ones (a tuning run given a larger budget
  // searches on where the smaller one validated). The lines from there on are first
  // copied to PATH.cut-at-line-N (nothing once written is lost); returns that name.
  std::string DropFromLastRead();
  // Appends one game line (sealed with its checksum) and hands it to the OS; throws
  // std::runtime_error naming the file when the write fails (disk full).
  void Append(const nlohmann::ordered_json& game);
  // fsync: every appended line is on the disk. Throws when it fails.
  void Sync();
  const std::string& path() const { return path_; }

 private:
  void Resume(const nlohmann::ordered_json& header);
  void Extend(const nlohmann::ordered_json& header, std::int64_t good_bytes);
  // True when `header` is `was_header` made larger (growable keys grown, appendable lists
  // appended to); `grew` says how, `appended` whether a list was appended to.
  bool Extends(const nlohmann::ordered_json& was_header,
               const nlohmann::ordered_json& header, std::string* grew,
               bool* appended) const;
  void StartOverKeepingGames(const nlohmann::ordered_json& header,
                             const nlohmann::ordered_json& was_header,
                             std::int64_t good_bytes, const std::string& side_file);
  std::string KeepCutOff(std::int64_t offset, std::int64_t line) const;
  // The refusal of a stream whose header `was` is not `now` (nor `now` made smaller):
  // every key that differs with both values, how a run could be extended, what to do.
  std::string DifferentRunMessage(const nlohmann::ordered_json& was,
                                  const nlohmann::ordered_json& now) const;

  std::string path_;
  int fd_ = -1;
  std::int64_t existing_ = 0;
  std::int64_t read_ = 0;
  std::int64_t last_offset_ = 0;  // where the line ReadExisting returned last starts
  std::string recovery_;
  std::string extended_;
  std::string from_compressed_;
  std::vector<std::string> growable_;
  std::vector<std::string> appendable_;
  std::function<void()> before_start_over_;
  std::unique_ptr<StreamReader> reader_;
  std::unique_ptr<ReusableGames> reusable_;
  bool renumbered_ = false;
};

// The JSON line of a played game.
nlohmann::ordered_json GameJson(const Job& job, const MatchResult& result);

// A key path where `a` and `b` first differ ("run.pairs", "run.resolved[2]"), or ""
// when equal. (A refused resume also says how two differing specs differ: which
// parameter, or which SimuroSot library file changed.)
std::string FirstDifference(const nlohmann::ordered_json& a,
                            const nlohmann::ordered_json& b,
                            const std::string& prefix = "");

}  // namespace pitchlab
