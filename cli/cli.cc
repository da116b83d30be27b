// The app: every registered command and every kind's shortcut, parsed once; under
// mpirun rank 0 runs the command and the other ranks serve its games.
#include <algorithm>
#include <csignal>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "experiments/run/mpi/cluster.h"

namespace pitchlab {
namespace {

struct Registered {
  std::string name;
  int rank;
  CommandAdder add;
};

std::vector<Registered>& Registry() {
  static std::vector<Registered> commands;
  return commands;
}

std::string& InvocationText() {
  static std::string text;
  return text;
}
std::vector<std::string>& InvocationArgs() {
  static std::vector<std::string> args;
  return args;
}

// POSIX shell quoting: bare when safe, else in single quotes.
std::string ShellWord(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                          "0123456789_-./=:,+@%") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int RunCommand(int argc, char** argv) {
  SetInvocation(argc, argv);
  CLI::App app{"pitchlab: plays, tests and tunes centralized robot-soccer strategies"};
  app.set_version_flag(
      "--version", std::string("pitchlab " PITCHLAB_VERSION "\n") + ClusterVersionText());
  app.require_subcommand(1);
  std::vector<Registered> registered = Registry();
  std::sort(registered.begin(), registered.end(),
            [](const Registered& a, const Registered& b) {
              return std::tie(a.rank, a.name) < std::tie(b.rank, b.name);
            });
  std::vector<std::pair<CLI::App*, CommandRunner>> commands;
  auto add = [&](CommandAdder adder) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRunner run = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  // The run family first (run, then each kind's shortcut), then the rest by rank.
  auto it = registered.begin();
  for (; it != registered.end() && it->rank <= 0; ++it) add(it->add);
  AddKindCommands(app, &commands);
  for (; it != registered.end(); ++it) add(it->add);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // --help, or what was wrong with the arguments
    try {
      FlushStandardOutput();
    } catch (const std::exception& flush) {
      std::cerr << "pitchlab: error: " << flush.what() << "\n";
      return 1;
    }
    return code;
  }
  try {
    int code = 0;
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) {
        code = run();
        break;
      }
    }
    // What a command printed must have reached its reader (a full disk, /dev/full, a
    // closed pipe): else the command failed, whatever it returned.
    FlushStandardOutput();
    return code;
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

bool RegisterCommand(const char* name, int rank, CommandAdder add) {
  Registry().push_back({name, rank, add});
  return true;
}

const std::string& Invocation() { return InvocationText(); }

void SetInvocation(int argc, char** argv) {
  std::string text = "pitchlab";
  InvocationArgs().clear();
  for (int i = 1; i < argc; ++i) {
    text += " " + ShellWord(argv[i]);
    InvocationArgs().push_back(argv[i]);
  }
  InvocationText() = text;
}

std::string ResultInvocation() {
  std::string text = "pitchlab";
  const std::vector<std::string>& args = InvocationArgs();
  for (std::size_t i = 0; i < args.size(); ++i) {
    bool dropped = false;
    for (const NoResultFlag& f : kNoResultFlags) {
      const std::string name = f.name;
      if (args[i] == name) {
        if (f.takes_value) ++i;  // "--out DIR"
        dropped = true;
        break;
      }
      if (args[i].starts_with(name + "=")) {  // "--out=DIR"
        dropped = true;
        break;
      }
    }
    if (!dropped) text += " " + ShellWord(args[i]);
  }
  return text;
}

// Under mpirun or srun (experiments/run/mpi/cluster.h) rank 0 runs the command and the
// other ranks serve its games; otherwise nothing differs from a plain run.
int RunCli(int argc, char** argv) {
  // A closed pipe on stdout (`pitchlab strategies | head -1`) is a write error that
  // FlushStandardOutput reports (exit 1, a message on stderr), not a SIGPIPE death
  // (exit 141). Child processes get the default back (posix_spawn's SETSIGDEF).
  std::signal(SIGPIPE, SIG_IGN);
  std::optional<ClusterSession> cluster;
  try {
    cluster.emplace();
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: " << e.what() << "\n";
    return 1;
  }
  if (cluster->rank() > 0) return cluster->Serve();
  return RunCommand(argc, argv);
}

}  // namespace pitchlab
