#include "experiments/kinds/kinds_doc.h"

#include <fmt/format.h>

#include <vector>

#include "base/suggest.h"
#include "experiments/kinds/experiment_config.h"

namespace pitchlab {
namespace {

struct Row {
  std::string key, type, fallback, allowed, flag, help;
};

// The keys every kind shares (experiment_config.h, the loader).
std::vector<Row> SharedRows() {
  return {
      {"kind", "choice", "(required)", "one of " + JoinNames(KindNames()), "",
       "the experiment kind: its section [KIND] holds the keys below"},
      {"title", "string", "\"\"", "a string", "", "free text for the summary"},
      {"seed", "integer", "1", "an integer in [0, 9223372036854775807]", "--seed",
       "the run seed: every game seed derives from it"},
      {"pairs", "integer", "10", "an integer in [1, 10000000]", "--pairs",
       "side-swapped pairs per encounter, sweep point or tuning candidate; the most an "
       "SPRT plays"},
      {"minutes", "number", "10", "a number in [0.01, 120]", "--minutes",
       "the match length: the whole match, two equal halves (the only unit of length)"},
      {"keep_replays", "string", "\"\"", "a replay selection", "--keep-replays",
       "games whose replay is kept in OUT/replays (all, first:N, goals, own_goals, "
       "fouls, "
       "disallowed, draws; ',' = or, '+' = and)"},
      {"match", "table", "{}", "match conditions", "--match",
       "[match]: every match condition by its dotted key (`pitchlab conditions`)"},
  };
}

std::vector<Row> KindRows(const Kind& kind) {
  std::vector<Row> rows;
  const bool shortcut = kind.shortcut() != nullptr;
  for (const KeyInfo* k : kind.Keys()) {
    rows.push_back({k->name, KeyTypeName(k->type),
                    k->required ? "(required)" : k->default_text, k->Allowed(),
                    shortcut && !k->flag_hidden ? k->FlagName() : "", k->help});
  }
  return rows;
}

std::string Text(const std::vector<Row>& rows) {
  std::size_t wk = 3, wt = 4, wd = 7;
  for (const Row& r : rows) {
    wk = std::max(wk, r.key.size());
    wt = std::max(wt, r.type.size());
    wd = std::max(wd, r.fallback.size());
  }
  const std::string row = "  {:<" + std::to_string(wk) + "}  {:<" + std::to_string(wt) +
                          "}  {:<" + std::to_string(wd) + "}  {}\n";
  std::string out = fmt::format(fmt::runtime(row), "key", "type", "default", "meaning");
  for (const Row& r : rows) {
    out += fmt::format(
        fmt::runtime(row), r.key, r.type, r.fallback,
        r.help + " (" + r.allowed + (r.flag.empty() ? "" : "; " + r.flag) + ")");
  }
  return out;
}

std::string Markdown(const std::vector<Row>& rows, bool flags) {
  std::string out = flags ? "| key | type | default | allowed | flag | meaning |\n"
                            "|---|---|---|---|---|---|\n"
                          : "| key | type | default | allowed | meaning |\n"
                            "|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    out += "| `" + r.key + "` | " + r.type + " | `" + r.fallback + "` | " + r.allowed +
           " | " + (flags ? (r.flag.empty() ? "" : "`" + r.flag + "`") + " | " : "") +
           r.help + " |\n";
  }
  return out;
}

}  // namespace

std::string KindKeysText(const Kind* kind) {
  if (kind != nullptr) {
    std::string out = fmt::format("[{}] {}\n", kind->name(), kind->summary());
    if (const KindShortcut* s = kind->shortcut()) {
      out += fmt::format("  (shortcut: pitchlab {}; the flags are in parentheses)\n",
                         s->command);
    }
    return out + Text(KindRows(*kind));
  }
  std::string out = "the keys every kind shares (top level):\n" + Text(SharedRows());
  for (const Kind* k : Kinds()) out += "\n" + KindKeysText(k);
  return out;
}

std::string ConfigKeysMarkdown() {
  std::string md =
      "# Experiment config keys\n\n"
      "Generated from the kinds' key tables by `pitchlab run --keys --markdown` (a test "
      "checks that this page is current). A config is a TOML file: the shared keys at "
      "the top level, the kind's keys in its section `[KIND]`; `pitchlab run CONFIG "
      "--set KEY=VALUE` sets any of them, and a kind's shortcut command takes them as "
      "flags. The reader checks every key before any game (experiments/kinds/"
      "experiment_config.h).\n\n"
      "## Shared keys\n\n" +
      Markdown(SharedRows(), true);
  for (const Kind* k : Kinds()) {
    md += fmt::format("\n## kind = \"{}\"\n\n{}.", k->name(), k->summary());
    if (const KindShortcut* s = k->shortcut()) {
      md += fmt::format(" Shortcut: `pitchlab {}` ({}).", s->command, s->description);
    }
    md += "\n\n" + Markdown(KindRows(*k), k->shortcut() != nullptr);
  }
  return md;
}

}  // namespace pitchlab
