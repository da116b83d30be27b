// The flags several commands take, each defined and validated once: the same name,
// help, range and error everywhere. CLI11's own checks let NaN through (every
// comparison with NaN is false) and read "-1" into an unsigned option as 2^64 - 1, so
// numbers are checked here, as whole strings (base/parse_number.h).
//
//   --seed N        the run seed, a whole number in [0, 2^63 - 1] (a config's seed range)
//   --minutes X     match length, the whole match of two halves, in [0.01, 120]
//   --threads N     worker threads, [0, 1024], 0 = all cores
//   --match K=V     a match condition (repeatable)
//   --out DIR       the output folder
//   --json          print one JSON object instead of text
//   --quiet         no progress on stderr
//   --keep-replays  which games keep their replay
//   --set K=V       any config key (repeatable)
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace pitchlab {

// The flags that change no result, only where a run writes, how fast it runs and what
// it prints (ResultInvocation, commands.h, leaves them out of what summaries quote).
struct NoResultFlag {
  const char* name;
  bool takes_value;
};
inline constexpr NoResultFlag kNoResultFlags[] = {{"--out", true},
                                                  {"--threads", true},
                                                  {"--replay-dir", true},
                                                  {"--quiet", false},
                                                  {"--json", false}};

// The largest run seed: a config's seed is a TOML integer.
inline constexpr std::uint64_t kMaxRunSeed = (std::uint64_t{1} << 63) - 1;

// Validators: a finite number in [lo, hi]; a finite number in (0, hi]; a whole decimal
// number in [lo, hi] (normalised to its plain text, so "010" is ten).
CLI::Validator FiniteRange(double lo, double hi);
CLI::Validator PositiveUpTo(double hi);
CLI::Validator WholeRange(std::int64_t lo, std::int64_t hi);
CLI::Validator SeedText();  // a whole number in [0, kMaxRunSeed]

// As text (for a config made from flags) or as the number.
CLI::Option* AddSeedFlag(CLI::App* cmd, std::string* seed, const std::string& help = "");
CLI::Option* AddSeedFlag(CLI::App* cmd, std::uint64_t* seed,
                         const std::string& help = "");
CLI::Option* AddMinutesFlag(CLI::App* cmd, std::string* minutes,
                            const std::string& help = "");
CLI::Option* AddMinutesFlag(CLI::App* cmd, double* minutes, const std::string& help = "");
CLI::Option* AddThreadsFlag(CLI::App* cmd, int* threads);
CLI::Option* AddMatchFlag(CLI::App* cmd, std::vector<std::string>* settings);
CLI::Option* AddSetFlag(CLI::App* cmd, std::vector<std::string>* assignments);
CLI::Option* AddOutFlag(CLI::App* cmd, std::string* out, const std::string& help);
CLI::Option* AddJsonFlag(CLI::App* cmd, bool* json, const std::string& help = "");
CLI::Option* AddQuietFlag(CLI::App* cmd, bool* quiet);
CLI::Option* AddKeepReplaysFlag(CLI::App* cmd, std::string* selection,
                                const std::string& where);

}  // namespace pitchlab
