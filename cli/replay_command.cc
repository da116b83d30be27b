// `pitchlab replay FILE`: summarises a replay file, or exports it as JSON lines; with
// --verify it first plays the match again from the replay's header and checks that
// every tick and the match hash agree (experiments/run/replays/replay_check.h).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "base/text_file.h"
#include "cli/commands.h"
#include "engine/replay.h"
#include "engine/replay_calls.h"
#include "experiments/run/replays/checked_replay.h"

namespace pitchlab {
namespace {

struct ReplayOptions {
  std::string file;
  std::string jsonl;  // "-" for stdout
  bool verify = false;
};

void PrintSummary(const std::string& file, const Replay& replay) {
  const ReplayHeader& h = replay.header;
  std::cout << fmt::format("{}: {} (home) vs {} (away), field {}, seed {}\n", file,
                           h.home_name, h.away_name, h.field_name, h.seed);
  std::cout << fmt::format("{} ticks at {} Hz ({:.1f} s), match hash {:016x}\n",
                           replay.ticks.size(), h.decision_hz,
                           replay.ticks.size() / h.decision_hz, replay.match_hash);
  if (!replay.ticks.empty()) {
    const TickRecord& last = replay.ticks.back();
    std::cout << fmt::format("final score {} - {}\n", last.score[0], last.score[1]);
  }
  if (replay.version < 3) {
    std::cout << fmt::format(
        "(a version {} replay: its calls carry no rule, restart or own-goal flag, its "
        "ticks no velocities)\n",
        replay.version);
  } else if (!replay.HasVelocities()) {
    std::cout << fmt::format("(a version {} replay: its ticks carry no velocities)\n",
                             replay.version);
  }
  for (const CallEntry& c : CallsOf(replay)) std::cout << "  " << CallText(c) << "\n";
}

int RunReplay(const ReplayOptions& o) {
  const Replay replay = ReadCheckedReplay(o.file, o.verify);
  if (o.jsonl.empty()) {
    PrintSummary(o.file, replay);
    return 0;
  }
  if (o.jsonl == "-") {
    ExportReplayJsonl(replay, std::cout);
    return 0;
  }
  std::ostringstream text;
  ExportReplayJsonl(replay, text);
  WriteFileAtomically(o.jsonl, text.str(), WriteTarget::kAlsoDevice);
  std::cout << "wrote " << replay.ticks.size() + 1 << " lines to " << o.jsonl << "\n";
  return 0;
}

}  // namespace

CommandRunner AddReplayCommand(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Summarise a replay file (teams, score, every call), or export it as JSON lines");
  // No CLI::ExistingFile check: ReadReplay's error names the file and says what is wrong.
  cmd->add_option("file", o->file, "Replay file written by 'pitchlab match --replay'")
      ->required();
  cmd->add_option(
      "--jsonl", o->jsonl,
      "Export as JSON lines to this file ('-' for stdout): a header line, then "
      "one line per tick");
  cmd->add_flag("--verify", o->verify,
                "Play the match again from the replay's header and check that every tick "
                "and the match hash agree (exit 1 when they do not)");
  return [o] { return RunReplay(*o); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("replay", 40, AddReplayCommand);
}  // namespace

}  // namespace pitchlab
