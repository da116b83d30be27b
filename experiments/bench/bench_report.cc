#include "experiments/bench/bench_report.h"

#include <fmt/format.h>
#include <tbb/info.h>

#include <vector>

#include "base/number_format.h"

namespace pitchlab {
namespace {

std::string Hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

// Only the 5-minute floor has a reference hash.
bool ReferenceFloor(const BenchOptions& o) { return o.minutes == 5.0; }

}  // namespace

nlohmann::ordered_json BenchJson(const BenchOptions& o, const BenchRun& run) {
  nlohmann::ordered_json out;
  out["signature"] = Hex(run.signature);
  out["games"] = run.games;
  out["minutes"] = o.minutes;
  out["reps"] = o.reps;
  out["floor_hash"] = Hex(run.floor_hash);
  if (ReferenceFloor(o))
    out["floor_is_reference"] = run.floor_hash == kReferenceFloorHash;
  std::vector<double> all_games, all_floors;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const BenchPairing& p : run.pairings) {
    const double g = Median(p.game_seconds), f = Median(p.floor_seconds);
    all_games.insert(all_games.end(), p.game_seconds.begin(), p.game_seconds.end());
    all_floors.insert(all_floors.end(), p.floor_seconds.begin(), p.floor_seconds.end());
    nlohmann::ordered_json row;
    row["home"] = p.home;
    row["away"] = p.away;
    row["seconds_per_game"] = g;
    row["floor_seconds"] = f;
    row["ratio"] = f > 0 ? g / f : 0.0;
    rows.push_back(row);
  }
  out["pairings"] = rows;
  out["ratio_all"] =
      Median(all_floors) > 0 ? Median(all_games) / Median(all_floors) : 0.0;
  if (o.scaling) out["speedup_2_threads"] = Median(run.speedups);
  return out;
}

std::string BenchText(const BenchOptions& o, const BenchRun& run) {
  std::vector<double> all_games, all_floors;
  for (const BenchPairing& p : run.pairings) {
    all_games.insert(all_games.end(), p.game_seconds.begin(), p.game_seconds.end());
    all_floors.insert(all_floors.end(), p.floor_seconds.begin(), p.floor_seconds.end());
  }
  std::string text = fmt::format(
      "pitchlab bench: {} games ({} pairings x 1 side-swapped pair, {}-minute games), 1 "
      "thread,\n"
      "{} repetitions; each pairing timed right after a Box2D-only floor match "
      "(engine/floor_scene.h)\n\n",
      run.games, run.pairings.size(), FormatDouble(o.minutes), o.reps);
  text +=
      fmt::format("{:<38} {:>9} {:>9} {:>7}\n", "pairing", "s/game", "floor s", "ratio");
  for (const BenchPairing& p : run.pairings) {
    const double g = Median(p.game_seconds), f = Median(p.floor_seconds);
    text += fmt::format("{:<38} {:>9.4f} {:>9.4f} {:>6.2f}x\n", p.home + " vs " + p.away,
                        g, f, f > 0 ? g / f : 0.0);
  }
  const double ratio_all =
      Median(all_floors) > 0 ? Median(all_games) / Median(all_floors) : 0.0;
  text += fmt::format("{:<38} {:>9.4f} {:>9.4f} {:>6.2f}x\n", "all (medians)",
                      Median(all_games), Median(all_floors), ratio_all);
  if (o.scaling) {
    text += fmt::format(
        "\nbatch runner, {} games: 2 threads / 1 thread = {:.2f}x games/s (median of {}; "
        "this machine has {} cores)\n",
        2 * run.games, Median(run.speedups), run.speedups.size(),
        tbb::info::default_concurrency());
  }
  text += "\nfloor hash " + Hex(run.floor_hash);
  if (ReferenceFloor(o)) {
    text += run.floor_hash == kReferenceFloorHash
                ? " (the reference floor's: the same scene)"
                : " (not the reference floor's " + Hex(kReferenceFloorHash) +
                      ": another Box2D or compiler?)";
  }
  text += "\nsignature " + Hex(run.signature) + "\n";
  return text;
}

int RunBench(const BenchOptions& o, std::ostream& out, std::ostream& err) {
  BenchRun run;
  try {
    run = RunBenchSuite(o);
  } catch (const BenchNotDeterministic& e) {
    err << "bench: " << e.what() << "\n";
    return 1;
  }
  if (o.json) {
    out << BenchJson(o, run).dump(2) << "\n";
  } else {
    out << BenchText(o, run);
  }
  return 0;
}

}  // namespace pitchlab
