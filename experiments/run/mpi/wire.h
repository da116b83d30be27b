// The bytes ranks exchange (experiments/run/mpi/cluster.h): a job as everything a rank
// needs to play it without the command that made it -- both entrants' specs with their
// resolved texts and base folders (a receiving rank resolves the spec again, its
// relative paths read from the same absolute folder as on rank 0, and checks it gets
// the same team), the match config as JSON, the seed, whether to audit the teams -- and
// a played game (its MatchResult and the teams' audits), every number bit for bit.
// Little-endian fixed-width integers, doubles by their bits, strings with their length:
// no text formatting, so nothing is rounded on the way.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "engine/match.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"

namespace pitchlab {

class WireWriter {
 public:
  void U64(std::uint64_t v);
  void I64(std::int64_t v) { U64(static_cast<std::uint64_t>(v)); }
  void F64(double v);
  void Str(std::string_view s);
  const std::string& bytes() const { return bytes_; }
  std::string Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Throws std::runtime_error when a message ends early or a length is impossible (a
// bug, or ranks running different builds).
class WireReader {
 public:
  explicit WireReader(std::string_view bytes) : bytes_(bytes) {}
  std::uint64_t U64();
  std::int64_t I64() { return static_cast<std::int64_t>(U64()); }
  int Int();  // an I64 that must fit an int
  double F64();
  std::string Str();
  bool done() const { return pos_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

void WriteResult(WireWriter& w, const MatchResult& r);
MatchResult ReadResult(WireReader& r);

// A played game without its replay: the result, then the audits when there are any.
void WritePlayed(WireWriter& w, const PlayedGame& game);
PlayedGame ReadPlayed(WireReader& r);

// Whether WriteJob can carry `job`: a rank rebuilds it from text, so both teams must be
// registered strategies (a scenario's held-wheel teams are made in code), and it may
// have no scripted start, no tick limit and ask for no replay.
bool JobTravels(const Job& job);
// `match_json` is MatchConfigJson(*job.match), made once per config by the caller.
// Throws std::logic_error for a job that does not travel.
void WriteJob(WireWriter& w, const Job& job, const std::string& match_json);

// What a rank resolved already: each entrant spec and each match config once.
class JobDecoder {
 public:
  explicit JobDecoder(int rank) : rank_(rank) {}
  // Rebuilds a job WriteJob wrote. Throws std::runtime_error when this rank resolves a
  // spec or reads the match config differently from the sending rank (another build,
  // or files that differ between the machines), naming both texts.
  Job Read(WireReader& r);

 private:
  EntrantPtr Entrant(const std::string& spec, const std::string& canonical,
                     const std::string& resolved, const std::string& base_dir);
  std::shared_ptr<const MatchConfig> Match(const std::string& json);

  int rank_;
  std::mutex mutex_;  // players decode jobs on several threads
  std::map<std::string, EntrantPtr> entrants_;
  std::map<std::string, std::shared_ptr<const MatchConfig>> matches_;
};

}  // namespace pitchlab
