// `pitchlab bench`: the build's signature and speed, as Stockfish's `bench`.
//
// A fixed set of games (every pairing of the built-in teams -- every registered strategy
// that is not a foreign library, in name order --, self-pairings included, one
// side-swapped pair each, 5-minute games, fixed seeds) is played on the runner
// (experiments/run/batch_runner.h) on one thread, a pairing's two games at a time. The
// FNV-1a of their match hashes, in order, is the build's signature: two builds that
// print the same signature play the same games. Each pairing's games are timed right
// after a Box2D-only floor match (engine/floor_scene.h), so the printed ratio (seconds
// per game / seconds per floor match, medians over repetitions) compares numbers
// measured moments apart on the same, possibly busy, machine; the pairings are
// interleaved within each repetition. `scaling` also plays the set twice over on the
// runner at 1 and at 2 threads, interleaved, for the ratio of games per second.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pitchlab {

struct MatchConfig;

struct BenchOptions {
  int reps = 3;
  double minutes = 5.0;  // per game; the signature and the reference floor are for 5
  bool scaling = false;
  bool json = false;
};

// The reference floor's end hash for seed 1 and 300 s (Box2D 2.4.1, GCC 12, x86-64).
inline constexpr std::uint64_t kReferenceFloorHash = 0x373d6c5cb09fedf1ull;

struct BenchPairing {
  std::string home, away;
  std::vector<double> game_seconds;   // per game, one per repetition (s)
  std::vector<double> floor_seconds;  // the floor match before them (s)
};

struct BenchRun {
  std::uint64_t signature = 0;
  std::int64_t games = 0;
  std::uint64_t floor_hash = 0;
  std::vector<BenchPairing> pairings;  // in schedule order
  // 2-thread games/s over 1-thread games/s, one per repetition (`scaling` only).
  std::vector<double> speedups;
};

// A game played twice gave two hashes: the engine is not deterministic.
class BenchNotDeterministic : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Plays the suite. Throws BenchNotDeterministic.
BenchRun RunBenchSuite(const BenchOptions& options);

// The signature alone, the number RunBenchSuite prints for games of `minutes` under
// `match`'s conditions (its half_duration is replaced): the suite's games played once
// on `threads` threads (0: all cores; the games are the same on any number), with no
// floor and no timing. What tests/experiments/bench/signature_test.cc pins.
std::uint64_t BenchSignature(double minutes, const MatchConfig& match, int threads);

double Median(std::vector<double> v);

}  // namespace pitchlab
