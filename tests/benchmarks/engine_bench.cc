// Engine speed: µs per tick and seconds per full match (two moving teams, referee,
// statistics and hash included) against the floor, the same field with only Box2D
// stepping at its usual settings (60 Hz, 8 velocity / 3 position iterations,
// continuous collision on); and matches/s at 1 and 2 threads. The figures that matter
// are ratios measured in one run, printed at the end:
//   match / floor   (target <= 1.0)
//   2 threads / 1   (target >= 1.9)
// Run: ./build/release/engine_bench  [--benchmark_min_time=...]
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <map>
#include <string>

#include "engine/match.h"
#include "engine/physics_world.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/job.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

constexpr double kMinutes = 10.0;  // a full match: two halves of 5 minutes
const char* kTeamSpec = "chaser";

MatchConfig FullMatch() {
  MatchConfig c;
  c.half_duration = kMinutes * 30.0;
  return c;
}

void BM_FullMatch(benchmark::State& state) {
  const MatchConfig config = FullMatch();
  std::int64_t ticks = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto home = MakeStrategy(kTeamSpec);
    auto away = MakeStrategy(kTeamSpec);
    Match match(config, *home, *away, seed++);
    const MatchResult r = match.Run();
    ticks += r.ticks;
    benchmark::DoNotOptimize(r.hash);
  }
  // (ticks * 1e-6) per second, inverted: microseconds per tick.
  state.counters["us_per_tick"] =
      benchmark::Counter(static_cast<double>(ticks) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullMatch)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The floor: the same bodies in the same world, Box2D stepping alone once per 1/60 s
// with continuous collision on. Bodies are kept moving (velocities set towards the
// ball every step, which costs next to nothing) so contacts happen as in a match.
void BM_Box2dFloor(benchmark::State& state) {
  const MatchConfig config = FullMatch();
  const std::int64_t steps = config.TicksPerHalf() * 2;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    PhysicsWorld world(config);
    world.box2d().SetContinuousPhysics(true);
    b2Body* ball = nullptr;
    std::vector<b2Body*> robots;
    for (b2Body* b = world.box2d().GetBodyList(); b; b = b->GetNext()) {
      if (b->GetType() != b2_dynamicBody) continue;
      if (b->GetFixtureList()->GetType() == b2Shape::e_circle)
        ball = b;
      else
        robots.push_back(b);
    }
    ball->SetLinearVelocity(b2Vec2(15.0f, 7.0f));
    for (std::int64_t i = 0; i < steps; ++i) {
      const b2Vec2 target = ball->GetPosition();
      for (b2Body* r : robots) {
        b2Vec2 d = target - r->GetPosition();
        d.Normalize();
        r->SetLinearVelocity(20.0f * d);  // 2 m/s in Box2D's decimetre units
      }
      world.StepBox2dOnly(1.0 / 60.0);
    }
    ticks += steps;
    benchmark::DoNotOptimize(ball->GetPosition().x);
  }
  state.counters["us_per_tick"] =
      benchmark::Counter(static_cast<double>(ticks) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Box2dFloor)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Matches per second when `threads` workers play 4 * threads full matches.
void BM_ParallelMatches(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto config = std::make_shared<const MatchConfig>(FullMatch());
  const EntrantPtr team = MakeEntrant(kTeamSpec);
  const Schedule schedule({team, team}, RoundRobin(2), 2 * threads, 100, config);
  BatchOptions options;
  options.threads = threads;
  std::int64_t matches = 0;
  std::uint64_t hash = 0;
  for (auto _ : state) {
    matches += RunBatch(
        schedule.size(), [&](std::int64_t i) { return schedule.At(i); }, options,
        [&](const Job&, const PlayedGame& g) {
          hash ^= g.result.hash;
          return true;
        });
  }
  benchmark::DoNotOptimize(hash);
  state.counters["matches_per_s"] =
      benchmark::Counter(static_cast<double>(matches), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParallelMatches)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(4.0);

// Records every run's figures so the ratios can be printed after the table. With
// --benchmark_repetitions=N (and --benchmark_enable_random_interleaving=true, so the
// 1- and 2-thread runs alternate in time on a shared machine) each figure is the median
// over the repetitions, and the range is printed too.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;  // skip mean/median/stddev rows
      const std::string key = r.run_name.function_name +
                              (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
      for (const auto& [k, c] : r.counters) counters_[key + ":" + k].push_back(c.value);
    }
  }
  void PrintRatios() const {
    const double match_us = Median("BM_FullMatch:us_per_tick");
    const double floor_us = Median("BM_Box2dFloor:us_per_tick");
    const double m1 = Median("BM_ParallelMatches/1:matches_per_s");
    const double m2 = Median("BM_ParallelMatches/2:matches_per_s");
    std::printf("\nfull match: %.2f us/tick, %.3f s per %.0f-minute match\n", match_us,
                match_us * 1e-6 * kMinutes * 3600, kMinutes);
    std::printf("Box2D floor: %.2f us/tick, %.3f s per match\n", floor_us,
                floor_us * 1e-6 * kMinutes * 3600);
    if (floor_us > 0)
      std::printf("ratio match / floor: %.2fx (target <= 1.0)\n", match_us / floor_us);
    std::printf("matches/s (median of %zu): 1 thread %.2f, 2 threads %.2f",
                Count("BM_ParallelMatches/1:matches_per_s"), m1, m2);
    if (m1 > 0) std::printf(", speed-up %.2fx (target >= 1.9)", m2 / m1);
    std::printf("\n");
    const std::vector<double>* r1 = Find("BM_ParallelMatches/1:matches_per_s");
    const std::vector<double>* r2 = Find("BM_ParallelMatches/2:matches_per_s");
    if (r1 && r2 && r1->size() == r2->size() && r1->size() > 1) {
      // Repetition i of both ran close together in time (interleaved): their ratio is
      // the least disturbed by the other load on the machine.
      std::vector<double> ratios;
      for (std::size_t i = 0; i < r1->size(); ++i) ratios.push_back((*r2)[i] / (*r1)[i]);
      std::sort(ratios.begin(), ratios.end());
      std::printf("speed-up per repetition: median %.2fx, range %.2f-%.2fx\n",
                  MedianOf(ratios), ratios.front(), ratios.back());
    }
  }

 private:
  static double MedianOf(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  const std::vector<double>* Find(const std::string& k) const {
    auto it = counters_.find(k);
    return it == counters_.end() ? nullptr : &it->second;
  }
  double Median(const std::string& k) const {
    const auto* v = Find(k);
    return v ? MedianOf(*v) : 0.0;
  }
  std::size_t Count(const std::string& k) const {
    const auto* v = Find(k);
    return v ? v->size() : 0;
  }
  std::map<std::string, std::vector<double>> counters_;
};

}  // namespace
}  // namespace pitchlab

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  pitchlab::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
