// `pitchlab bench`: the build's signature and speed, as Stockfish's `bench`.
//
// A fixed set of games (every pairing of the built-in teams -- every registered strategy
// that is not a foreign library, in name order --, self-pairings included, one
// side-swapped pair each, 5-minute games, fixed seeds) is played on one thread. The
// FNV-1a of their match hashes, in order, is the build's signature: two builds that
// print the same signature play the same games. Each pairing's games are
// timed right after a Box2D-only floor match (engine/floor_scene.h), so the printed
// ratio (seconds per game / seconds per floor match, medians over repetitions) compares
// numbers measured moments apart on the same, possibly busy, machine. `--scaling` also
// plays the set through the batch runner on 1 and on 2 threads, interleaved, and prints
// the ratio of games per second.
#include <fmt/format.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/fnv1a.h"
#include "base/number_format.h"
#include "engine/floor_scene.h"
#include "cli/commands.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr std::uint64_t kBenchSeed = 20150901;  // fixed: the signature depends on it
constexpr std::uint64_t kFloorSeed = 1;
// The reference floor's end hash for seed 1 and 300 s (Box2D 2.4.1, GCC 12, x86-64).
constexpr std::uint64_t kReferenceFloorHash = 0x373d6c5cb09fedf1ull;

struct BenchOptions {
  int reps = 3;
  double minutes = 5.0;
  bool scaling = false;
  bool json = false;
};

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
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

// Every pairing i <= j of the built-in teams, one pair each.
Schedule BenchSchedule(const std::vector<std::string>& specs, double minutes,
                       std::int64_t pairs) {
  std::vector<EncounterDef> encounters;
  const int n = static_cast<int>(specs.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) encounters.push_back(EncounterDef{i, j, nullptr});
  }
  auto match = std::make_shared<MatchConfig>();
  match->half_duration = minutes * 30.0;
  return Schedule(MakeEntrants(specs), std::move(encounters), pairs, kBenchSeed,
                  std::move(match));
}

std::uint64_t FoldHash(std::uint64_t signature, std::uint64_t hash) {
  std::string bytes(8, '\0');
  for (int b = 0; b < 8; ++b) bytes[b] = static_cast<char>((hash >> (8 * b)) & 0xffu);
  return Fnv1a64(bytes, signature);
}

std::string Hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

int RunBench(const BenchOptions& o) {
  const std::vector<std::string> teams = BuiltInTeams();
  const Schedule schedule = BenchSchedule(teams, o.minutes, 1);
  const int encounters = static_cast<int>(schedule.encounters().size());
  std::vector<std::vector<double>> game_s(encounters), floor_s(encounters);
  std::vector<std::uint64_t> hashes(schedule.size(), 0);
  std::uint64_t floor_hash = 0;
  const double floor_seconds = o.minutes * 60.0;
  for (int rep = 0; rep < o.reps; ++rep) {
    for (int e = 0; e < encounters; ++e) {
      auto start = std::chrono::steady_clock::now();
      floor_hash = RunFloorMatch(floor_seconds, kFloorSeed).hash;
      floor_s[e].push_back(SecondsSince(start));
      // Jobs 2e and 2e + 1: the schedule is pair-major and has one pair.
      start = std::chrono::steady_clock::now();
      for (std::int64_t side = 0; side < 2; ++side) {
        const std::int64_t index = 2 * e + side;
        const std::uint64_t hash = PlayGame(schedule.At(index)).result.hash;
        if (rep > 0 && hash != hashes[index]) {
          std::cerr << "bench: game " << index << " played twice gave two hashes (" << Hex(hash)
                    << ", " << Hex(hashes[index]) << "): the engine is not deterministic\n";
          return 1;
        }
        hashes[index] = hash;
      }
      game_s[e].push_back(SecondsSince(start) / 2.0);
    }
  }
  std::uint64_t signature = kFnv1a64Offset;
  for (const std::uint64_t h : hashes) signature = FoldHash(signature, h);

  // Games per second through the batch runner at 1 and 2 threads, interleaved.
  std::vector<double> speedups;
  if (o.scaling) {
    const Schedule batch = BenchSchedule(teams, o.minutes, 2);
    auto job_at = [&](std::int64_t i) { return batch.At(i); };
    for (int rep = 0; rep < o.reps; ++rep) {
      double rate[2] = {0.0, 0.0};
      for (int t = 1; t <= 2; ++t) {
        BatchOptions options;
        options.threads = t;
        const auto start = std::chrono::steady_clock::now();
        const std::int64_t played = RunBatch(batch.size(), job_at, options,
                                             [](const Job&, const PlayedGame&) { return true; });
        rate[t - 1] = static_cast<double>(played) / SecondsSince(start);
      }
      speedups.push_back(rate[1] / rate[0]);
    }
  }

  nlohmann::ordered_json out;
  out["signature"] = Hex(signature);
  out["games"] = schedule.size();
  out["minutes"] = o.minutes;
  out["reps"] = o.reps;
  out["floor_hash"] = Hex(floor_hash);
  const bool reference_floor = o.minutes == 5.0;
  if (reference_floor) out["floor_is_reference"] = floor_hash == kReferenceFloorHash;
  std::vector<double> all_games, all_floors;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int e = 0; e < encounters; ++e) {
    const EncounterDef& enc = schedule.encounters()[e];
    const double g = Median(game_s[e]), f = Median(floor_s[e]);
    all_games.insert(all_games.end(), game_s[e].begin(), game_s[e].end());
    all_floors.insert(all_floors.end(), floor_s[e].begin(), floor_s[e].end());
    nlohmann::ordered_json row;
    row["home"] = teams[enc.a];
    row["away"] = teams[enc.b];
    row["seconds_per_game"] = g;
    row["floor_seconds"] = f;
    row["ratio"] = f > 0 ? g / f : 0.0;
    rows.push_back(row);
  }
  out["pairings"] = rows;
  const double ratio_all = Median(all_floors) > 0 ? Median(all_games) / Median(all_floors) : 0.0;
  out["ratio_all"] = ratio_all;
  if (o.scaling) out["speedup_2_threads"] = Median(speedups);

  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format(
      "pitchlab bench: {} games ({} pairings x 1 side-swapped pair, {}-minute games), 1 thread,\n"
      "{} repetitions; each pairing timed right after a Box2D-only floor match "
      "(engine/floor_scene.h)\n\n",
      schedule.size(), encounters, FormatDouble(o.minutes), o.reps);
  std::cout << fmt::format("{:<38} {:>9} {:>9} {:>7}\n", "pairing", "s/game", "floor s",
                           "ratio");
  for (const auto& row : rows) {
    std::cout << fmt::format("{:<38} {:>9.4f} {:>9.4f} {:>6.2f}x\n",
                             row["home"].get<std::string>() + " vs " +
                                 row["away"].get<std::string>(),
                             row["seconds_per_game"].get<double>(),
                             row["floor_seconds"].get<double>(), row["ratio"].get<double>());
  }
  std::cout << fmt::format("{:<38} {:>9.4f} {:>9.4f} {:>6.2f}x\n", "all (medians)",
                           Median(all_games), Median(all_floors), ratio_all);
  if (o.scaling) {
    std::cout << fmt::format(
        "\nbatch runner, {} games: 2 threads / 1 thread = {:.2f}x games/s (median of {}; "
        "this machine has {} cores)\n",
        2 * schedule.size(), Median(speedups), speedups.size(),
        tbb::info::default_concurrency());
  }
  std::cout << "\nfloor hash " << Hex(floor_hash);
  if (reference_floor) {
    std::cout << (floor_hash == kReferenceFloorHash
                      ? " (the reference floor's: the same scene)"
                      : " (not the reference floor's " + Hex(kReferenceFloorHash) +
                            ": another Box2D or compiler?)");
  }
  std::cout << "\nsignature " << Hex(signature) << "\n";
  return 0;
}

}  // namespace

CommandRunner AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Play a fixed set of games on one thread: print the build's signature (the hash of "
      "their hashes) and the speed per pairing as a ratio to a Box2D-only floor measured "
      "in the same run");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--reps", o->reps, "Repetitions; medians are printed")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--minutes", o->minutes,
                  "Match length in minutes (the signature and the reference floor hash are "
                  "for 5)")
      ->check(CLI::Range(0.01, 60.0));
  cmd->add_flag("--scaling", o->scaling,
                "Also play twice as many games through the batch runner on 1 and 2 threads "
                "and print the speed-up");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return RunBench(*o); };
}

}  // namespace pitchlab
