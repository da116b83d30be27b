#include "cli/config_command.h"

#include <iostream>

#include "experiments/kinds/experiment_runner.h"

namespace pitchlab {
namespace {

std::string& InvocationText() {
  static std::string text;
  return text;
}

// POSIX shell quoting: bare when safe, else in single quotes.
std::string ShellWord(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+@%") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

const std::string& Invocation() { return InvocationText(); }

void SetInvocation(int argc, char** argv) {
  std::string text = "pitchlab";
  for (int i = 1; i < argc; ++i) text += " " + ShellWord(argv[i]);
  InvocationText() = text;
}

CLI::Option* AddMatchFlag(CLI::App* cmd, std::vector<std::string>* flags) {
  return cmd
      ->add_option("--match", *flags,
                   "Match condition KEY=VALUE (repeatable), e.g. field=vsss or "
                   "camera.position_noise=0.002; `pitchlab conditions` lists every key")
      ->allow_extra_args(false)  // one assignment per --match, never a positional
      ->type_name("KEY=VALUE");
}

int RunConfigCommand(ExperimentConfig config, const ConfigCommandOptions& options) {
  config.command = Invocation();
  RunOptions run;
  run.out_dir = options.out_dir;
  run.threads = options.threads;
  run.progress = !options.quiet;
  const RunOutcome r = RunExperiment(config, run);
  if (options.json) {
    std::cout << r.summary[ExperimentKindName(config.kind)].dump(2) << "\n";
    return 0;
  }
  std::cout << r.text;
  std::cout << "\nreport: " << r.out_dir << "/summary.md  (" << r.games_played
            << " games played";
  if (r.games_resumed > 0) std::cout << ", " << r.games_resumed << " resumed from games.jsonl";
  std::cout << ")\nfiles:";
  for (const std::string& f : r.files) std::cout << " " << f;
  std::cout << "\n";
  return 0;
}

}  // namespace pitchlab
