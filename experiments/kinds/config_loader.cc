// Reading and validating experiment configs (experiment_config.h): the keys every kind
// shares here, the kind's section by its kind (kind.h).
#include <toml++/toml.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <stdexcept>

#include "base/number_format.h"
#include "base/paths.h"
#include "base/suggest.h"
#include "base/text_file.h"
#include "base/toml_section.h"
#include "experiments/config/match_section.h"
#include "experiments/kinds/experiment_config.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

// The kinds' names, and those of the kinds whose runs keep replays.
std::vector<std::string> KeepReplayKinds() {
  std::vector<std::string> out;
  for (const Kind* k : Kinds()) {
    if (k->keeps_replays()) out.emplace_back(k->name());
  }
  return out;
}

// The config's kind (its required key 'kind'); no section of another kind may be there.
const Kind* ReadKind(const TomlSection& top, const std::string& path) {
  const std::vector<std::string> kinds = KindNames();
  std::vector<std::string> allowed = {"kind",    "title",        "seed", "pairs",
                                      "minutes", "keep_replays", "match"};
  allowed.insert(allowed.end(), kinds.begin(), kinds.end());
  top.CheckNoUnknownKeys(allowed);
  if (!top.Has("kind")) {
    throw std::invalid_argument(path + ":1:1: missing required key 'kind' (one of " +
                                JoinNames(kinds) + ")");
  }
  const std::string name = top.Choice("kind", "", kinds);
  for (const std::string& k : kinds) {
    if (k != name && top.Has(k)) {
      throw std::invalid_argument(top.At(k) + "section [" + k +
                                  "] does not belong to kind '" + name + "' (use [" +
                                  name + "])");
    }
  }
  return FindKind(name);
}

// The declared type of `key` (dotted from the root), when a kind's table or the shared
// keys declare it as text: its value is then taken as text as written.
bool IsTextKey(const std::string& key) {
  if (key == "title" || key == "kind" || key == "keep_replays") return true;
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) return false;
  const Kind* kind = FindKind(key.substr(0, dot));
  if (kind == nullptr) return false;
  for (const KeyInfo* k : kind->Keys()) {
    if (k->name == key.substr(dot + 1)) {
      return k->type == KeyType::kString || k->type == KeyType::kChoice ||
             k->type == KeyType::kSpec;
    }
  }
  return false;
}

// Sets the dotted `key` of `root` to the TOML value `node`; `what` names the
// assignment in messages ("--set KEY=VALUE", "--entrants").
void Assign(toml::table& root, const std::string& key, toml::node&& node,
            const std::string& what) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
    if (parts.back().empty()) {
      throw std::invalid_argument(what + ": empty part in key '" + key + "'");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (!n->is_table()) {
      throw std::invalid_argument(what + ": '" + parts[i] + "' of key '" + key +
                                  "' is not a table in the config (it holds " +
                                  TomlTypeDescription(*n) + ")");
    }
    t = n->as_table();
  }
  // Moved, not copied: a copy would lose the source (the flag) that errors name.
  t->insert_or_assign(parts.back(), std::move(node));
}

// Applies one `--set KEY=VALUE` to the parsed file (experiment_config.h); returns KEY.
std::string ApplySet(const std::string& assignment, toml::table& root) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--set " + assignment +
                                ": must be KEY=VALUE (a dotted config key, e.g. "
                                "tune.budget_games=200 or seed=5)");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const std::string source = "--set " + key;
  const bool quoted = !value.empty() && (value[0] == '"' || value[0] == '\'');
  toml::table parsed;
  if (IsTextKey(key) && !quoted) {
    parsed = toml::parse("v = " + TomlString(value), source);
  } else {
    try {
      parsed = toml::parse("v = " + value, source);
    } catch (const toml::parse_error&) {
      parsed = toml::parse("v = " + TomlString(value), source);  // plain text: a string
    }
  }
  Assign(root, key, std::move(*parsed.get("v")), "--set " + assignment);
  return key;
}

// Applies a shortcut command's flag (experiment_config.h); returns its key.
std::string ApplyFlag(const ConfigOverrides::Flag& f, toml::table& root) {
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + f.toml, f.flag);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(f.flag + ": '" + f.toml + "' is not a value of key '" +
                                f.key + "': " + std::string(e.description()));
  }
  Assign(root, f.key, std::move(*parsed.get("v")), f.flag);
  return f.key;
}

// `path` names the file in messages; `c.path` is `config_path` ("" for a command's).
ExperimentConfig ReadConfig(toml::table root, const std::string& path,
                            const std::string& config_path, const std::string& name,
                            const std::string& base_dir,
                            const ConfigOverrides& overrides) {
  if (!(overrides.minutes == 0.0 ||
        (overrides.minutes >= 0.01 && overrides.minutes <= 120.0))) {
    throw std::invalid_argument(
        "--minutes: must be a finite number in [0.01, 120], got " +
        FormatDouble(overrides.minutes));
  }
  const std::int64_t file_pairs = [&] {
    const toml::node* n = root.get("pairs");
    return n != nullptr && n->is_integer() ? n->as_integer()->get() : std::int64_t{10};
  }();
  std::vector<std::string> set_keys;
  for (const ConfigOverrides::Flag& f : overrides.flags)
    set_keys.push_back(ApplyFlag(f, root));
  for (const std::string& a : overrides.set) set_keys.push_back(ApplySet(a, root));
  ExperimentConfig c;
  c.path = config_path;
  c.base_dir = base_dir;
  c.name = name;
  const TomlSection top(path, root, "");
  c.kind = ReadKind(top, path);
  c.title = top.String("title", "");
  if (top.Has("keep_replays")) {
    if (!c.kind->keeps_replays()) {
      throw std::invalid_argument(top.At("keep_replays") + "keep_replays is for kinds " +
                                  JoinNames(KeepReplayKinds()));
    }
    try {
      c.keep_replays = ReplaySelection::Parse(top.String("keep_replays", ""));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(top.At("keep_replays") + e.what());
    }
  }
  c.seed = static_cast<std::uint64_t>(top.Int("seed", 1, 0, INT64_MAX));
  // The file's value is checked even when --pairs replaces it: a broken config is
  // broken whatever the command line says.
  c.pairs = top.Int("pairs", 10, 1, kMaxPairs);
  if (overrides.pairs > 0) c.pairs = overrides.pairs;
  const MatchSection m = ReadMatchSection(top, overrides.match, overrides.minutes);
  c.minutes = m.minutes;
  c.match = m.match;
  const std::string kind(c.kind->name());
  const toml::table* section = top.Table(kind);
  const toml::table empty;
  c.section = c.kind->Read(TomlSection(path, section != nullptr ? *section : empty, kind),
                           SectionReading{c, file_pairs, overrides.pairs, set_keys});
  return c;
}

}  // namespace

std::string ExperimentConfig::kind_name() const {
  return kind == nullptr ? std::string() : std::string(kind->name());
}

RunContext ExperimentConfig::Context(const std::string& out_dir, int threads,
                                     bool progress) const {
  RunContext r;
  r.seed = seed;
  r.pairs = pairs;
  r.minutes = minutes;
  r.match = match;
  r.base_dir = base_dir;
  r.threads = threads;
  r.out_dir = out_dir;
  r.progress = progress;
  r.keep_replays = keep_replays;
  return r;
}

ExperimentConfig ParseExperimentConfig(const std::string& text, const std::string& path,
                                       const ConfigOverrides& overrides) {
  if (!overrides.set.empty()) {
    // The file as it is must be valid: a broken config is broken whatever --set says.
    ConfigOverrides without = overrides;
    without.set.clear();
    ParseExperimentConfig(text, path, without);
  }
  return ReadConfig(ParseTomlOrThrow(text, path), path, path,
                    std::filesystem::path(path).stem().string(), BaseDirOf(path),
                    overrides);
}

ExperimentConfig LoadExperimentConfig(const std::string& path,
                                      const ConfigOverrides& overrides) {
  return ParseExperimentConfig(ReadTextFile(path, "experiment config", kMaxConfigBytes),
                               path, overrides);
}

ExperimentConfig MakeExperimentConfig(toml::table root, const std::string& name,
                                      const std::string& what,
                                      const ConfigOverrides& overrides) {
  return ReadConfig(std::move(root), what, "", name, "", overrides);
}

}  // namespace pitchlab
