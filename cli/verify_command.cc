// `pitchlab verify DIR [--games K] [--seed N]`: checks a run's folder as fishtest checks
// its workers (experiments/run/stream/stream_verify.h): every line of DIR/games.jsonl
// (checksum, fields, job order), the manifest's game count, and K games chosen from the
// run's seed played again, each of which must reproduce its line exactly. Exit 1 on
// any problem.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "base/parse_number.h"
#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "experiments/run/stream/folder_verify.h"

namespace pitchlab {
namespace {

struct VerifyCommandOptions {
  std::string dir;
  std::int64_t games = 8;
  std::string seed;  // "" = the run's
  int threads = 0;
};

int RunVerify(const VerifyCommandOptions& o) {
  VerifyOptions options;
  options.games = o.games;
  options.threads = o.threads;
  if (!o.seed.empty()) options.seed = ParseUint64OrThrow(o.seed, "--seed");
  const FolderVerification v = VerifyRunFolder(o.dir, options);
  const VerifyReport& report = v.report;
  const std::string& stream = v.stream;
  std::cout << fmt::format("{}: {} games, every line's checksum and fields checked\n",
                           stream, report.games);
  std::cout << fmt::format(
      "played again: {} game(s) chosen with seed {}{}\n", report.replayed.size(),
      report.seed, report.replayed.empty() ? "" : " (jobs " + [&] {
        std::string jobs;
        for (std::int64_t j : report.replayed) {
          jobs += (jobs.empty() ? "" : ", ") + std::to_string(j);
        }
        return jobs;
      }() + ")");
  if (report.replays_checked > 0) {
    std::cout << fmt::format(
        "kept replays: {} read, checksums and match hashes checked\n",
        report.replays_checked);
  }
  for (const std::string& n : report.notes) std::cout << "note: " << n << "\n";
  for (const std::string& p : report.problems) std::cout << "problem: " << p << "\n";
  if (!report.ok()) {
    std::cout << fmt::format("FAILED: {} problem(s)\n", report.problems.size());
    return 1;
  }
  std::cout
      << "OK: every line checks, and every game played again gives its line exactly\n";
  return 0;
}

}  // namespace

CommandRunner AddVerifyCommand(CLI::App& app) {
  auto o = std::make_shared<VerifyCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Verify a run's folder: check every line of its games.jsonl (checksums, fields, "
      "order) and play K of its games again (chosen from the run's seed); each must "
      "reproduce its line. Exit 1 on any problem");
  cmd->add_option("dir", o->dir, "The run's output folder (or its games.jsonl)")
      ->required();
  cmd->add_option("--games", o->games, "Games to play again (all when the run has fewer)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}))
      ->capture_default_str();
  AddSeedFlag(cmd, &o->seed, "Seed that chooses the games (default: the run's seed)");
  AddThreadsFlag(cmd, &o->threads);
  return [o] { return RunVerify(*o); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("verify", 30, AddVerifyCommand);
}  // namespace

}  // namespace pitchlab
