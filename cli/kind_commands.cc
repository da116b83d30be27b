// The shortcut commands of the experiment kinds (experiments/kinds/kind.h): `pitchlab
// match`, `tournament`, `test`, `tune`, ... are `pitchlab run` of a config made from
// flags. Each flag is a key of the kind's table (its name, help and check come from
// there) or a shared one (shared_flags.h); its text becomes the TOML value of its key,
// and the config is read and validated exactly as a file's (errors name the flag).
#include <toml++/toml.h>

#include <cctype>
#include <deque>
#include <iostream>
#include <memory>

#include "base/number_format.h"
#include "cli/commands.h"
#include "cli/run_report.h"
#include "cli/shared_flags.h"
#include "experiments/kinds/experiment_runner.h"

namespace pitchlab {
namespace {

// One key's flag and what the command line gave it.
struct KeyFlag {
  const KeyInfo* key = nullptr;
  std::string text;                // a value flag
  std::vector<std::string> texts;  // a repeatable one
  bool on = false;                 // a boolean flag
  CLI::Option* option = nullptr;
};

struct KindCommand {
  const Kind* kind = nullptr;
  std::deque<KeyFlag> keys;  // stable addresses: CLI11 writes into them
  std::string seed, minutes, pairs, keep_replays, out, replay_dir;
  std::vector<std::string> match, set;
  int threads = 0;
  bool json = false, quiet = false;
  CLI::Option* pairs_option = nullptr;
};

std::string TypeName(const KeyInfo& k) {
  if (!k.flag_type.empty()) return k.flag_type;
  switch (k.type) {
    case KeyType::kInteger:
      return "INT";
    case KeyType::kNumber:
      return "NUMBER";
    case KeyType::kSpec:
      return "SPEC";
    case KeyType::kSpecList:
      return "SPEC;SPEC...";
    case KeyType::kNumberList:
      return "X,Y...";
    default:
      return "TEXT";
  }
}

std::string FlagHelp(const KeyInfo& k) {
  std::string help = k.flag_help;
  if (help.empty()) {
    help = k.help;
    if (!help.empty()) help[0] = static_cast<char>(std::toupper(help[0]));
    if (!k.default_text.empty() && k.type != KeyType::kBool && !k.flag_required) {
      help += " (default " + k.default_text + ")";
    }
  }
  return help;
}

// `e`'s message named by `flag` (once: a form may name it already).
std::string NamedBy(const std::string& flag, const std::exception& e) {
  const std::string what = e.what();
  return what.starts_with("--") ? what : flag + ": " + what;
}

// The flag's assignments, keys made dotted from the root.
void AddAssignments(const Kind& kind, const KeyInfo& key, const std::string& text,
                    ConfigOverrides* o) {
  const std::string flag = key.FlagName();
  std::vector<FlagAssignment> list;
  try {
    list = key.form ? key.form(text) : DefaultFlagForm(key, text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(NamedBy(flag, e));
  }
  for (const FlagAssignment& a : list) {
    const std::string dotted =
        a.key.starts_with("/") ? a.key.substr(1) : std::string(kind.name()) + "." + a.key;
    o->flags.push_back({dotted, a.toml, flag});
  }
}

int RunKindCommand(const KindCommand& c) {
  const Kind& kind = *c.kind;
  const KindShortcut& sc = *kind.shortcut();
  ConfigOverrides o;
  o.match = c.match;
  o.set = c.set;
  if (!c.seed.empty()) o.flags.push_back({"seed", c.seed, "--seed"});
  if (!c.minutes.empty()) o.flags.push_back({"minutes", c.minutes, "--minutes"});
  if (!c.pairs.empty()) o.flags.push_back({"pairs", c.pairs, sc.pairs_flag});
  if (!c.keep_replays.empty()) {
    o.flags.push_back({"keep_replays", TomlString(c.keep_replays), "--keep-replays"});
  }
  for (const KeyFlag& f : c.keys) {
    const std::string flag = f.key->FlagName();
    if (f.key->type == KeyType::kBool) {
      if (f.on)
        o.flags.push_back({std::string(kind.name()) + "." + f.key->name, "true", flag});
      continue;
    }
    if (f.key->flag_repeatable) {
      for (const std::string& t : f.texts) AddAssignments(kind, *f.key, t, &o);
      continue;
    }
    if (f.option->count() > 0) {
      AddAssignments(kind, *f.key, f.text, &o);
      continue;
    }
    for (const auto& [name, text] : sc.flag_defaults) {
      if (name == flag) AddAssignments(kind, *f.key, text, &o);
    }
  }
  toml::table root;
  root.insert("kind", std::string(kind.name()));
  root.insert("pairs", sc.pairs);
  root.insert("minutes", sc.minutes);
  ExperimentConfig config =
      MakeExperimentConfig(std::move(root), sc.config_name, "pitchlab " + sc.command, o);
  config.command = Invocation();
  config.result_command = ResultInvocation();
  RunOptions options;
  options.out_dir = !c.out.empty() ? c.out : sc.default_out ? sc.default_out(config) : "";
  options.replay_dir = c.replay_dir;
  if (options.out_dir.empty() && options.replay_dir.empty())
    options.replay_dir = "results/replays";
  options.threads = c.threads;
  options.progress = !c.quiet;
  const RunOutcome r = RunExperiment(config, options);
  if (c.json) {
    const nlohmann::ordered_json& j =
        r.console_json.is_null() ? r.summary[std::string(kind.name())] : r.console_json;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << r.text;
  if (const std::string lines = RunReportLines(r); !lines.empty())
    std::cout << "\n" << lines;
  return 0;
}

// The subcommand of `kind`'s shortcut, its flags bound to `c`.
CLI::App* AddKindCommand(CLI::App& app, const Kind& kind, KindCommand* c) {
  const KindShortcut& sc = *kind.shortcut();
  CLI::App* cmd = app.add_subcommand(sc.command, sc.description);
  c->kind = &kind;
  for (const KeyInfo* key : kind.Keys()) {
    if (key->flag_hidden) continue;
    KeyFlag& f = c->keys.emplace_back();
    f.key = key;
    const std::string flag = key->FlagName();
    if (key->type == KeyType::kBool) {
      f.option = cmd->add_flag(flag, f.on, FlagHelp(*key));
    } else if (key->flag_repeatable) {
      f.option = cmd->add_option(flag, f.texts, FlagHelp(*key))
                     ->allow_extra_args(false)
                     ->type_name(TypeName(*key));
    } else {
      f.option = cmd->add_option(flag, f.text, FlagHelp(*key))->type_name(TypeName(*key));
      for (const auto& [name, text] : sc.flag_defaults) {
        if (name == flag) f.option->default_str(text);
      }
    }
    if (key->flag_required) f.option->required();
  }
  if (!sc.pairs_flag.empty()) {
    c->pairs_option = cmd->add_option(sc.pairs_flag, c->pairs, sc.pairs_help)
                          ->check(WholeRange(1, 10'000'000))
                          ->default_str(std::to_string(sc.pairs));
  }
  AddSeedFlag(cmd, &c->seed)->default_str("1");
  AddMinutesFlag(cmd, &c->minutes)->default_str(FormatDouble(sc.minutes));
  AddMatchFlag(cmd, &c->match);
  AddSetFlag(cmd, &c->set);
  AddThreadsFlag(cmd, &c->threads);
  const std::string out_help =
      sc.default_out
          ? "Output folder (games.jsonl is the checkpoint: rerun to resume)"
          : "Also write the run's folder here (games.jsonl, summary, manifest; "
            "then a rerun resumes); without it nothing is written";
  AddOutFlag(cmd, &c->out, out_help);
  AddJsonFlag(cmd, &c->json, "Print the summary as one JSON object");
  AddQuietFlag(cmd, &c->quiet);
  if (kind.keeps_replays()) {
    AddKeepReplaysFlag(cmd, &c->keep_replays, "OUT/replays (or --replay-dir)");
    cmd->add_option("--replay-dir", c->replay_dir,
                    "Folder of the replays --keep-replays keeps (default OUT/replays; "
                    "results/replays without --out)");
  }
  return cmd;
}

}  // namespace

void AddKindCommands(CLI::App& app,
                     std::vector<std::pair<CLI::App*, CommandRunner>>* commands) {
  for (const Kind* kind : Kinds()) {
    if (kind->shortcut() == nullptr) continue;
    auto c = std::make_shared<KindCommand>();
    CLI::App* cmd = AddKindCommand(app, *kind, c.get());
    commands->emplace_back(cmd, [c] { return RunKindCommand(*c); });
  }
}

}  // namespace pitchlab
