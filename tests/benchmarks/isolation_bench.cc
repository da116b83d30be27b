// The cost of isolation, per call and per tick: a foreign team against `idle` in
// 1-minute matches, each of its libraries played in-process (isolate=none) and in a
// pitchlab-team-host child (isolate=process, the default):
//   simurosot  the sample SimuroSot team (strategies/examples/sample_team/ sample_team.c)
//   plugin     the example C++ plugin (strategies/examples/keeper_striker/)
// The four are played interleaved (one game of each per round, --rounds rounds, the
// same seed for the four in a round) because the machine is shared and its speed moves;
// each figure is the median over rounds of µs per tick (wall clock, the start and stop
// of the child included). A team makes one call per tick (Strategy or decide), so µs
// per tick per team is µs per call; the overhead of isolation is the median over
// rounds of (isolate=process - isolate=none) within the round. Beside each: the CPU
// time per tick of pitchlab and its hosts together (getrusage of this process and of its
// collected children), which shows what the spinning of both sides costs.
// Run: ./build/release/isolation_bench [--rounds N] [--minutes M]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

struct Config {
  const char* kind;  // simurosot, plugin
  const char* isolate;
  std::string spec;
  std::vector<double> us_per_tick;      // one per round
  std::vector<double> cpu_us_per_tick;  // one per round
};

// CPU time (user + system) of this process and of its collected children, in s.
double CpuSeconds() {
  double s = 0.0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    s += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return s;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One game of `spec` against idle; µs per tick (and CPU µs per tick in `cpu_us`), or a
// negative number on a forfeit.
double Play(const StrategyDefPtr& def, const StrategyDefPtr& idle, double minutes,
            std::uint64_t seed, double* cpu_us, std::string* forfeit) {
  MatchConfig config;
  config.half_duration = minutes * 30.0;
  const double cpu_start = CpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  MatchResult r;
  {
    const std::unique_ptr<Strategy> home = def->Make();
    const std::unique_ptr<Strategy> away = idle->Make();
    Match match(config, *home, *away, seed);
    r = match.Run();
  }  // the host, if any, collected: its CPU time is counted
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = CpuSeconds() - cpu_start;
  if (r.forfeit) {
    *forfeit = r.forfeit->reason;
    return -1.0;
  }
  const double ticks = static_cast<double>(std::max<std::int64_t>(1, r.ticks));
  *cpu_us = cpu * 1e6 / ticks;
  return s * 1e6 / ticks;
}

int Main(int argc, char** argv) {
  int rounds = 15;
  double minutes = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--rounds" || a == "--minutes") && i + 1 < argc) {
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == nullptr || *end != '\0' || !(v > 0)) {
        std::fprintf(stderr, "isolation_bench: %s wants a positive number, not '%s'\n",
                     a.c_str(), argv[i]);
        return 2;
      }
      if (a == "--rounds") {
        rounds = static_cast<int>(v);
      } else {
        minutes = v;
      }
    } else {
      std::fprintf(stderr, "usage: isolation_bench [--rounds N] [--minutes M]\n");
      return 2;
    }
  }
  const std::string sample = std::string("lib=\"") + PITCHLAB_SAMPLE_TEAM_SO + "\"";
  const std::string plugin = std::string("lib=\"") + PITCHLAB_EXAMPLE_PLUGIN_SO + "\"";
  std::vector<Config> configs{
      {"simurosot", "none", "simurosot(" + sample + ",isolate=none)", {}, {}},
      {"simurosot", "process", "simurosot(" + sample + ",isolate=process)", {}, {}},
      {"plugin", "none", "plugin(" + plugin + ",isolate=none)", {}, {}},
      {"plugin", "process", "plugin(" + plugin + ",isolate=process)", {}, {}},
  };
  std::vector<StrategyDefPtr> defs;
  for (const Config& c : configs) defs.push_back(DefineStrategy(c.spec));
  const StrategyDefPtr idle = DefineStrategy("idle");
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t c = 0; c < configs.size(); ++c) {
      std::string forfeit;
      double cpu = 0.0;
      const double us =
          Play(defs[c], idle, minutes, static_cast<std::uint64_t>(r + 1), &cpu, &forfeit);
      if (us < 0) {
        std::fprintf(stderr, "isolation_bench: %s isolate=%s forfeited: %s\n",
                     configs[c].kind, configs[c].isolate, forfeit.c_str());
        return 1;
      }
      configs[c].us_per_tick.push_back(us);
      configs[c].cpu_us_per_tick.push_back(cpu);
    }
    std::fprintf(stderr, "\rround %d/%d", r + 1, rounds);
  }
  std::fprintf(stderr, "\n");
  std::printf(
      "a foreign team vs idle, %g-minute matches, %d rounds interleaved; "
      "medians (wall clock, one call per tick per team):\n",
      minutes, rounds);
  for (const Config& c : configs) {
    std::printf("  %-9s isolate=%-7s %7.2f us per tick   CPU %7.2f us per tick\n", c.kind,
                c.isolate, Median(c.us_per_tick), Median(c.cpu_us_per_tick));
  }
  for (std::size_t c = 0; c + 1 < configs.size(); c += 2) {
    std::vector<double> diff;
    for (int r = 0; r < rounds; ++r)
      diff.push_back(configs[c + 1].us_per_tick[r] - configs[c].us_per_tick[r]);
    const double none = Median(configs[c].us_per_tick);
    const double process = Median(configs[c + 1].us_per_tick);
    std::printf(
        "  overhead of isolation, %-9s %6.2f us per tick = per call, per isolated team "
        "(%.2fx)\n",
        configs[c].kind, Median(diff), none > 0 ? process / none : 0.0);
  }
  return 0;
}

}  // namespace
}  // namespace pitchlab

int main(int argc, char** argv) { return pitchlab::Main(argc, argv); }
