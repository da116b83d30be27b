// Batch runner speed and memory (issue 4's benchmark):
//  - games/s of a fixed round robin (4 built-in teams, 6 encounters, 1-minute games) at
//    1 thread and at all threads, repetitions interleaved (1, N, 1, N, ...) because the
//    machine is shared and noisy; parallel efficiency = (games/s at N) / (N x games/s
//    at 1), the median over repetitions of each adjacent pair's ratio (target >= 0.90),
//    beside the machine's own efficiency at the same moments (a loop that shares
//    nothing, 1 vs N threads) because other processes may be using the cores;
//  - peak memory flat in the number of games: the peak RSS of a child process that
//    plays 1,000 and one that plays 10,000 very short games (0.02 minutes), streaming to
//    games.jsonl as a real run does, and their median ratio (target about 1.0: a run
//    must not hold every game in memory).
// Run: ./build/release/batch_bench [--reps=N]   (the figures that matter are printed at
// the end). The child mode, `batch_bench --rss-child GAMES DIR`, is internal.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tbb/info.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "experiments/tournament/tournament.h"

namespace pitchlab {
namespace {

constexpr int kDefaultReps = 5;
constexpr double kThroughputMinutes = 1.0;
constexpr std::int64_t kThroughputPairs = 4;  // x 6 encounters x 2 = 48 games
constexpr double kRssMinutes = 0.02;

std::string Scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("pitchlab_batch_bench_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// The fixed tournament and its run context.
std::pair<TournamentDef, RunContext> Fixed(int threads, const std::string& out) {
  TournamentDef def;
  def.entrants = {"principle", "simurosot_default", "chaser", "wall"};
  RunContext run;
  run.pairs = kThroughputPairs;
  run.seed = 2024;
  run.match.half_duration = kThroughputMinutes * 30.0;
  run.threads = threads;
  run.out_dir = out;  // a real run streams its games to disk
  run.progress = false;
  return {def, run};
}

// User + system CPU time of every thread of this process (s).
double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto sec = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec;
  };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

// Measured figures, by name, in registration (= run) order.
std::map<std::string, std::vector<double>>& Figures() {
  static std::map<std::string, std::vector<double>> figures;
  return figures;
}

void BM_Tournament(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::string out = Scratch("t" + std::to_string(threads));
  double games_per_s = 0.0, cpu_per_game = 0.0, core_share = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(out);  // else the run would resume and play nothing
    state.ResumeTiming();
    const double cpu0 = ProcessCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    const auto [def, run] = Fixed(threads, out);
    const TournamentResult r = RunTournament(def, run);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = ProcessCpuSeconds() - cpu0;
    games_per_s = static_cast<double>(r.games_played) / s;
    cpu_per_game = cpu / static_cast<double>(r.games_played);
    core_share = cpu / (s * threads);
    benchmark::DoNotOptimize(r.summary);
  }
  std::filesystem::remove_all(out);
  state.counters["games_per_s"] = games_per_s;
  state.counters["cpu_ms_per_game"] = 1e3 * cpu_per_game;
  state.counters["core_share"] = core_share;
  const std::string t = std::to_string(threads);
  Figures()["games_per_s@" + t].push_back(games_per_s);
  Figures()["cpu_per_game@" + t].push_back(cpu_per_game);
  Figures()["core_share@" + t].push_back(core_share);
}

// The machine's own parallel efficiency at this moment: a loop with nothing shared,
// run on 1 and on N threads (same work per thread). On a shared machine other
// processes take cores; the runner cannot do better than this, so its efficiency is
// also printed relative to it.
void BM_Spin(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([] {
        double x = 0.0;
        for (long i = 0; i < 300'000'000L; ++i) x += static_cast<double>(i) * 1e-9;
        benchmark::DoNotOptimize(x);
      });
    }
    for (std::thread& t : pool) t.join();
    seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Figures()["spin_s@" + std::to_string(threads)].push_back(seconds);
}

// Plays `games` short games (chaser vs wall, all threads) into `dir`; the child's body.
int RssChild(std::int64_t games, const std::string& dir) {
  TournamentDef def;
  def.entrants = {"chaser", "wall"};
  RunContext run;
  run.pairs = games / 2;
  run.seed = 7;
  run.match.half_duration = kRssMinutes * 30.0;
  run.out_dir = dir;
  run.progress = false;
  std::filesystem::remove_all(dir);
  const TournamentResult r = RunTournament(def, run);
  std::filesystem::remove_all(dir);
  return r.games_played == games ? 0 : 3;
}

// Runs `batch_bench --rss-child games dir` and returns its peak RSS (kB), from wait4.
double ChildPeakRssKb(std::int64_t games) {
  const std::string count = std::to_string(games), dir = Scratch("rss" + count);
  char self[] = "/proc/self/exe";
  char flag[] = "--rss-child";
  std::vector<char> count_arg(count.begin(), count.end()),
      dir_arg(dir.begin(), dir.end());
  count_arg.push_back('\0');
  dir_arg.push_back('\0');
  char* argv[] = {self, flag, count_arg.data(), dir_arg.data(), nullptr};
  const pid_t pid = fork();
  if (pid == 0) {  // only exec after fork: the parent may have TBB threads
    execv(self, argv);
    _exit(127);
  }
  if (pid < 0) return -1.0;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    return -1.0;
  }
  return static_cast<double>(usage.ru_maxrss);  // kB on Linux
}

void BM_PeakRss(benchmark::State& state) {
  const std::int64_t games = state.range(0);
  double kb = 0.0;
  for (auto _ : state) kb = ChildPeakRssKb(games);
  if (kb < 0) state.SkipWithError("the child run failed");
  state.counters["peak_rss_kB"] = kb;
  Figures()["peak_rss_kB@" + std::to_string(games)].push_back(kb);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void PrintSummary(int n_threads) {
  auto& f = Figures();
  const auto& one = f["games_per_s@1"];
  const auto& all = f["games_per_s@" + std::to_string(n_threads)];
  std::vector<double> efficiency;
  for (std::size_t i = 0; i < std::min(one.size(), all.size()); ++i) {
    efficiency.push_back(all[i] / (n_threads * one[i]));
  }
  const auto& small = f["peak_rss_kB@1000"];
  const auto& large = f["peak_rss_kB@10000"];
  std::vector<double> rss_ratio;
  for (std::size_t i = 0; i < std::min(small.size(), large.size()); ++i) {
    rss_ratio.push_back(large[i] / small[i]);
  }
  std::printf("\nbatch runner, medians of %zu interleaved repetitions\n",
              efficiency.size());
  std::printf("  games/s at 1 thread            %8.2f\n", Median(one));
  std::printf("  games/s at %d threads           %8.2f\n", n_threads, Median(all));
  std::printf(
      "  parallel efficiency            %8.3f   (target >= 0.90; min %.3f, max %.3f)\n",
      Median(efficiency),
      efficiency.empty() ? 0.0 : *std::min_element(efficiency.begin(), efficiency.end()),
      efficiency.empty() ? 0.0 : *std::max_element(efficiency.begin(), efficiency.end()));
  // Wall efficiency = work ratio x core share: whether the runner adds work when
  // parallel (CPU per game at 1 / at N, 1.0 = none) and how much of N cores the run got
  // (below 1.0 when the runner leaves workers idle, or when other processes take the
  // cores: compare with the 1-thread share).
  const auto& spin1 = f["spin_s@1"];
  const auto& spinn = f["spin_s@" + std::to_string(n_threads)];
  std::vector<double> machine, relative;
  for (std::size_t i = 0; i < std::min(spin1.size(), spinn.size()); ++i) {
    machine.push_back(spin1[i] / spinn[i]);
    if (i < efficiency.size()) relative.push_back(efficiency[i] / machine.back());
  }
  std::printf(
      "  machine's own efficiency       %8.3f   (a loop sharing nothing, same moments)\n",
      Median(machine));
  std::printf("  runner efficiency / machine's  %8.3f\n", Median(relative));
  std::vector<double> work_ratio;
  const auto& cpu1 = f["cpu_per_game@1"];
  const auto& cpun = f["cpu_per_game@" + std::to_string(n_threads)];
  for (std::size_t i = 0; i < std::min(cpu1.size(), cpun.size()); ++i) {
    work_ratio.push_back(cpu1[i] / cpun[i]);
  }
  std::printf("  CPU ms per game, 1 / %d threads %6.1f / %.1f   (work ratio %.3f)\n",
              n_threads, 1e3 * Median(cpu1), 1e3 * Median(cpun), Median(work_ratio));
  std::printf(
      "  share of the cores it ran on   %8.3f at 1 thread, %.3f at %d   (1.0 = all)\n",
      Median(f["core_share@1"]), Median(f["core_share@" + std::to_string(n_threads)]),
      n_threads);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0)
    std::printf("  load average now               %8.2f\n", load[0]);
  if (small.empty() || large.empty()) return;
  std::printf("  peak RSS, 1,000 games          %8.0f kB\n", Median(small));
  std::printf("  peak RSS, 10,000 games         %8.0f kB\n", Median(large));
  std::printf("  peak RSS ratio 10k / 1k        %8.3f   (target about 1.0)\n",
              Median(rss_ratio));
}

}  // namespace
}  // namespace pitchlab

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--rss-child") == 0) {
    return pitchlab::RssChild(std::stoll(argv[2]), argv[3]);
  }
  int reps = pitchlab::kDefaultReps;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--reps=", 7) == 0) {
      reps = std::max(1, std::atoi(argv[i] + 7));
    } else {
      args.push_back(argv[i]);
    }
  }
  const int n_threads = tbb::info::default_concurrency();
  // Interleaved: 1, N, 1, N, ... then 1k, 10k, 1k, 10k, ... (registration order is run
  // order), one iteration each: a run is long enough to time by itself.
  for (int rep = 0; rep < reps; ++rep) {
    for (const int t : {1, n_threads}) {
      benchmark::RegisterBenchmark(("tournament/threads:" + std::to_string(t)).c_str(),
                                   pitchlab::BM_Tournament)
          ->Arg(t)
          ->Iterations(1)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
    for (const int t : {1, n_threads}) {
      benchmark::RegisterBenchmark(
          ("spin_calibration/threads:" + std::to_string(t)).c_str(), pitchlab::BM_Spin)
          ->Arg(t)
          ->Iterations(1)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (int rep = 0; rep < std::min(reps, 3); ++rep) {
    for (const std::int64_t games : {1000, 10000}) {
      benchmark::RegisterBenchmark("peak_rss", pitchlab::BM_PeakRss)
          ->Arg(games)
          ->Iterations(1)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  int bench_argc = static_cast<int>(args.size());
  benchmark::Initialize(&bench_argc, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  pitchlab::PrintSummary(n_threads);
  return 0;
}
