// `pitchlab verify DIR [--games K] [--seed N]`: checks a run's folder as fishtest checks
// its workers (experiments/run/stream/stream_verify.h): every line of DIR/games.jsonl
// (checksum, fields, job order), the manifest's game count, and K games chosen from the
// run's seed played again, each of which must reproduce its line exactly. Exit 1 on
// any problem.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/text_file.h"
#include "cli/shared_flags.h"
#include "cli/commands.h"
#include "experiments/run/stream/stream_verify.h"

namespace pitchlab {
namespace {

struct VerifyCommandOptions {
  std::string dir;
  std::int64_t games = 8;
  std::string seed;  // "" = the run's
  int threads = 0;
};

// Where the run read its specs' relative paths from: the manifest's "specs_folder"
// (the config's folder, relative to the run's), "" (the current directory) without one.
std::string SpecsFolder(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  if (!std::filesystem::exists(path)) return "";
  const auto m = nlohmann::json::parse(ReadTextFile(path, "manifest"), nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("specs_folder") ||
      !m["specs_folder"].is_string()) {
    return "";
  }
  std::error_code ec;
  return (std::filesystem::absolute(dir, ec) / m["specs_folder"].get<std::string>())
      .lexically_normal()
      .string();
}

// The manifest's game count against the stream's (a manifest is written when a run is
// complete, so the two agree for every finished run).
void CheckManifest(const std::string& dir, VerifyReport* report) {
  const std::string path = dir + "/manifest.json";
  if (!std::filesystem::exists(path)) return;
  const auto m = nlohmann::json::parse(ReadTextFile(path, "manifest"), nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("games") ||
      !m["games"].is_object()) {
    report->problems.push_back(path + ": not a pitchlab manifest (no 'games')");
    return;
  }
  const auto& g = m["games"];
  if (!g.value("played", nlohmann::json()).is_number_integer() ||
      !g.value("resumed", nlohmann::json()).is_number_integer()) {
    report->problems.push_back(path +
                               ": 'games.played' and 'games.resumed' must be integers");
    return;
  }
  const std::int64_t total =
      g["played"].get<std::int64_t>() + g["resumed"].get<std::int64_t>();
  if (total != report->games) {
    report->problems.push_back(
        fmt::format("{}: says the run has {} games, games.jsonl holds {}", path, total,
                    report->games));
  }
}

int RunVerify(const VerifyCommandOptions& o) {
  const bool is_dir = std::filesystem::is_directory(o.dir);
  const std::string dir =
      is_dir ? o.dir : std::filesystem::path(o.dir).parent_path().string();
  const std::string stream = is_dir ? o.dir + "/games.jsonl" : o.dir;
  if (!std::filesystem::exists(stream)) {
    throw std::runtime_error(
        "'" + o.dir +
        "' has no games.jsonl: nothing to verify (a run's folder keeps its games "
        "there; a folder whose games were not kept, such as a committed tuning run's, "
        "can only "
        "be checked by running its config again)");
  }
  VerifyOptions options;
  options.games = o.games;
  options.threads = o.threads;
  if (is_dir) {
    options.replay_dir = o.dir + "/replays";
    options.specs_dir = SpecsFolder(o.dir);
  }
  if (!o.seed.empty()) options.seed = std::stoull(o.seed);
  VerifyReport report = VerifyStream(stream, options);
  if (is_dir) CheckManifest(dir, &report);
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
