// The per-tick cost of isolation: the sample SimuroSot team
// (strategies/examples/sample_team/ sample_team.c) against `idle` in 1-minute matches,
// its library loaded in-process (isolate=none) and in a pitchlab-team-host child
// (isolate=process, the default). Printed at the end: both in µs per tick and the
// difference, which is what running one team's library in its own process costs per tick
// (two messages over a socket pair and two process switches), plus the start and stop of
// the child per game. Run: ./build/release/isolation_bench  [--benchmark_min_time=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr double kMinutes = 1.0;

void PlaySample(benchmark::State& state, const char* isolate) {
  MatchConfig config;
  config.half_duration = kMinutes * 30.0;
  const StrategyDefPtr sample =
      DefineStrategy(std::string("simurosot(lib=\"") + PITCHLAB_SAMPLE_TEAM_SO +
                     "\",isolate=" + isolate + ")");
  const StrategyDefPtr idle = DefineStrategy("idle");
  std::int64_t ticks = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const std::unique_ptr<Strategy> home = sample->Make();
    const std::unique_ptr<Strategy> away = idle->Make();
    Match match(config, *home, *away, seed++);
    const MatchResult r = match.Run();
    if (r.forfeit) state.SkipWithError(r.forfeit->reason.c_str());
    ticks += r.ticks;
    benchmark::DoNotOptimize(r.hash);
  }
  state.counters["us_per_tick"] =
      benchmark::Counter(static_cast<double>(ticks) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SampleInProcess(benchmark::State& state) { PlaySample(state, "none"); }
void BM_SampleInChild(benchmark::State& state) { PlaySample(state, "process"); }
BENCHMARK(BM_SampleInProcess)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_SampleInChild)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

class CostReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      for (const auto& [k, c] : r.counters)
        figures_[r.run_name.function_name + ":" + k] = c.value;
    }
  }
  void Print() const {
    const double in_process = Get("BM_SampleInProcess:us_per_tick");
    const double child = Get("BM_SampleInChild:us_per_tick");
    std::printf("\nsample vs idle, %.0f-minute matches (wall clock):\n", kMinutes);
    std::printf("  isolate=none    %.2f us/tick\n", in_process);
    std::printf("  isolate=process %.2f us/tick\n", child);
    std::printf("  cost of isolation: %.2f us per tick per isolated team (%.2fx)\n",
                child - in_process, in_process > 0 ? child / in_process : 0.0);
  }

 private:
  double Get(const std::string& k) const {
    const auto it = figures_.find(k);
    return it == figures_.end() ? 0.0 : it->second;
  }
  std::map<std::string, double> figures_;
};

}  // namespace
}  // namespace pitchlab

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  pitchlab::CostReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.Print();
  benchmark::Shutdown();
  return 0;
}
