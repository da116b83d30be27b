// `pitchlab verify DIR [--games K] [--seed N]`: checks a run's folder as fishtest checks
// its workers (experiments/run/stream/stream_verify.h): every line of DIR/games.jsonl
// (or games.jsonl.gz: checksum, fields, job order), every game against the schedule the
// header defines (its teams and seed; none beyond it, none missing), the manifest's
// game count, and K games chosen from the run's seed played again, each of which must
// reproduce its line exactly. Every problem is listed (the first kMaxListed of them, and
// how many there are); exit 1 on any.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "base/parse_number.h"
#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "experiments/kinds/kind.h"
#include "experiments/run/stream/folder_verify.h"

namespace pitchlab {
namespace {

// The most problems printed one by one; the rest are counted.
constexpr std::size_t kMaxListed = 20;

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
  options.schedule_of = StreamScheduleOfAnyKind;
  options.replay_of = ReplayStreamOfAnyKind;
  const FolderVerification v = VerifyRunFolder(o.dir, options);
  const VerifyReport& report = v.report;
  const std::string& stream = v.stream;
  std::cout << fmt::format("{}: {} games, every line's checksum and fields checked\n",
                           stream, report.games);
  std::cout << (report.schedule_replayed
                    ? fmt::format(
                          "schedule: every game's job, teams and seed checked against "
                          "the schedule the run's loop asks for, fed the stream's own "
                          "results ({} games)\n",
                          report.schedule_games)
                : report.schedule_checked
                    ? fmt::format(
                          "schedule: every game's job, teams and seed checked "
                          "against the header's schedule of {}{} games{}\n",
                          report.schedule_may_end_early ? "up to " : "",
                          report.schedule_games,
                          report.schedule_may_end_early ? " (the run may end early)" : "")
                    : std::string("schedule: none to check (the header defines none "
                                  "that this build can follow)\n"));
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
  for (std::size_t i = 0; i < report.problems.size() && i < kMaxListed; ++i)
    std::cout << "problem: " << report.problems[i] << "\n";
  if (report.problems.size() > kMaxListed) {
    std::cout << fmt::format("... and {} more problem(s), not listed\n",
                             report.problems.size() - kMaxListed);
  }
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
      "Verify a run's folder: check every line of its games.jsonl or games.jsonl.gz "
      "(checksums, fields, order, each game's teams and seed against the run's "
      "schedule) and play K of its games again (chosen from the run's seed); each must "
      "reproduce its line. Lists every problem; exit 1 on any");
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
