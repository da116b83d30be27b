#include "experiments/bench/bench_suite.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "base/fnv1a.h"
#include "engine/floor_scene.h"
#include "engine/match_config.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/job.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr std::uint64_t kBenchSeed = 20150901;  // fixed: the signature depends on it
constexpr std::uint64_t kFloorSeed = 1;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The built-in teams, by name: a strategy that takes a library (`plugin`, `simurosot`:
// they specialise their parameters from it) is foreign and needs a file, so it is not
// one.
std::vector<std::string> BuiltInTeams() {
  std::vector<std::string> names;
  for (const StrategyInfo* info : RegisteredStrategies()) {
    if (!info->specialise) names.push_back(info->name);
  }
  return names;
}

// Every pairing i <= j of the built-in teams, `pairs` pairs each, under `conditions`
// (default ones when null) `minutes` long.
Schedule BenchSchedule(const std::vector<std::string>& specs, double minutes,
                       std::int64_t pairs, const MatchConfig* conditions = nullptr) {
  std::vector<EncounterDef> encounters;
  const int n = static_cast<int>(specs.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) encounters.push_back(EncounterDef{i, j, nullptr});
  }
  auto match = conditions != nullptr ? std::make_shared<MatchConfig>(*conditions)
                                     : std::make_shared<MatchConfig>();
  match->half_duration = minutes * 30.0;
  return Schedule(MakeEntrants(specs), std::move(encounters), pairs, kBenchSeed,
                  std::move(match));
}

std::uint64_t FoldHash(std::uint64_t signature, std::uint64_t hash) {
  std::string bytes(8, '\0');
  for (int b = 0; b < 8; ++b) bytes[b] = static_cast<char>((hash >> (8 * b)) & 0xffu);
  return Fnv1a64(bytes, signature);
}

// The games' hashes in schedule order, folded.
std::uint64_t Signature(const std::vector<std::uint64_t>& hashes) {
  std::uint64_t signature = kFnv1a64Offset;
  for (const std::uint64_t h : hashes) signature = FoldHash(signature, h);
  return signature;
}

// Jobs [first, first + count) of `schedule` on the runner at `threads`; their hashes
// go to hashes[job index] when `hashes` is given. Returns how many were played.
std::int64_t PlayJobs(const Schedule& schedule, std::int64_t first, std::int64_t count,
                      int threads, std::vector<std::uint64_t>* hashes) {
  BatchOptions options;
  options.threads = threads;
  return RunBatch(
      count, [&](std::int64_t i) { return schedule.At(first + i); }, options,
      [&](const Job& job, const PlayedGame& game) {
        if (hashes != nullptr) (*hashes)[job.index] = game.result.hash;
        return true;
      });
}

// Games per second at 1 and 2 threads, interleaved: one ratio per repetition.
std::vector<double> Speedups(const std::vector<std::string>& teams,
                             const BenchOptions& o) {
  const Schedule batch = BenchSchedule(teams, o.minutes, 2);
  std::vector<double> speedups;
  for (int rep = 0; rep < o.reps; ++rep) {
    double rate[2] = {0.0, 0.0};
    for (int t = 1; t <= 2; ++t) {
      const auto start = std::chrono::steady_clock::now();
      const std::int64_t played = PlayJobs(batch, 0, batch.size(), t, nullptr);
      rate[t - 1] = static_cast<double>(played) / SecondsSince(start);
    }
    speedups.push_back(rate[1] / rate[0]);
  }
  return speedups;
}

}  // namespace

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

BenchRun RunBenchSuite(const BenchOptions& o) {
  const std::vector<std::string> teams = BuiltInTeams();
  const Schedule schedule = BenchSchedule(teams, o.minutes, 1);
  BenchRun run;
  run.games = schedule.size();
  for (const EncounterDef& e : schedule.encounters()) {
    run.pairings.push_back({teams[e.a], teams[e.b], {}, {}});
  }
  std::vector<std::uint64_t> hashes(schedule.size(), 0), again(schedule.size(), 0);
  const double floor_seconds = o.minutes * 60.0;
  for (int rep = 0; rep < o.reps; ++rep) {
    std::vector<std::uint64_t>& into = rep == 0 ? hashes : again;
    for (std::size_t e = 0; e < run.pairings.size(); ++e) {
      BenchPairing& pairing = run.pairings[e];
      auto start = std::chrono::steady_clock::now();
      run.floor_hash = RunFloorMatch(floor_seconds, kFloorSeed).hash;
      pairing.floor_seconds.push_back(SecondsSince(start));
      // Jobs 2e and 2e + 1: the schedule is pair-major and has one pair.
      const std::int64_t first = 2 * static_cast<std::int64_t>(e);
      start = std::chrono::steady_clock::now();
      PlayJobs(schedule, first, 2, 1, &into);
      pairing.game_seconds.push_back(SecondsSince(start) / 2.0);
      for (std::int64_t index = first; rep > 0 && index < first + 2; ++index) {
        if (again[index] == hashes[index]) continue;
        throw BenchNotDeterministic(fmt::format(
            "game {} played twice gave two hashes ({:016x}, {:016x}): the engine is not "
            "deterministic",
            index, again[index], hashes[index]));
      }
    }
  }
  run.signature = Signature(hashes);
  if (o.scaling) run.speedups = Speedups(teams, o);
  return run;
}

std::uint64_t BenchSignature(double minutes, const MatchConfig& match, int threads) {
  const Schedule schedule = BenchSchedule(BuiltInTeams(), minutes, 1, &match);
  std::vector<std::uint64_t> hashes(schedule.size(), 0);
  PlayJobs(schedule, 0, schedule.size(), threads, &hashes);
  return Signature(hashes);
}

}  // namespace pitchlab
