#include "cli/shared_flags.h"

#include <optional>

#include "base/number_format.h"
#include "base/parse_number.h"

namespace pitchlab {

CLI::Validator FiniteRange(double lo, double hi) {
  const std::string allowed = "[" + FormatDouble(lo) + ", " + FormatDouble(hi) + "]";
  return CLI::Validator(
      [lo, hi, allowed](std::string& text) -> std::string {
        const std::optional<double> v = ParseDouble(text);
        if (!v) return "must be a finite number in " + allowed + ", got '" + text + "'";
        if (*v < lo || *v > hi) return "must be in " + allowed + ", got " + text;
        return "";
      },
      "NUMBER in " + allowed);
}

CLI::Validator PositiveUpTo(double hi) {
  const std::string allowed = "(0, " + FormatDouble(hi) + "]";
  return CLI::Validator(
      [hi, allowed](std::string& text) -> std::string {
        const std::optional<double> v = ParseDouble(text);
        if (!v) return "must be a finite number in " + allowed + ", got '" + text + "'";
        if (!(*v > 0.0) || *v > hi) return "must be in " + allowed + ", got " + text;
        return "";
      },
      "NUMBER in " + allowed);
}

CLI::Validator WholeRange(std::int64_t lo, std::int64_t hi) {
  const std::string allowed = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, allowed](std::string& text) -> std::string {
        const std::optional<std::int64_t> v = ParseInt64(text);
        if (!v || *v < lo || *v > hi) {
          return "must be a whole number in " + allowed + ", got '" + text + "'";
        }
        text = std::to_string(*v);
        return "";
      },
      "INT in " + allowed);
}

CLI::Validator SeedText() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<std::uint64_t> v = ParseUint64(text);
        if (!v || *v > kMaxRunSeed) {
          return "must be a whole number from 0 to " + std::to_string(kMaxRunSeed) +
                 ", got '" + text + "'";
        }
        text = std::to_string(*v);
        return "";
      },
      "SEED");
}

CLI::Option* AddSeedFlag(CLI::App* cmd, std::string* seed, const std::string& help) {
  return cmd
      ->add_option("--seed", *seed,
                   help.empty() ? "Run seed (every game seed derives from it)" : help)
      ->check(SeedText());
}

CLI::Option* AddSeedFlag(CLI::App* cmd, std::uint64_t* seed, const std::string& help) {
  return cmd
      ->add_option("--seed", *seed,
                   help.empty() ? "Run seed (every game seed derives from it)" : help)
      ->check(SeedText())
      ->capture_default_str();
}

CLI::Option* AddMinutesFlag(CLI::App* cmd, double* minutes, const std::string& help) {
  return cmd
      ->add_option(
          "--minutes", *minutes,
          help.empty() ? "Match length in minutes (the whole match, two halves)" : help)
      ->check(FiniteRange(0.01, 120.0))
      ->capture_default_str();
}

CLI::Option* AddMinutesFlag(CLI::App* cmd, std::string* minutes,
                            const std::string& help) {
  return cmd
      ->add_option(
          "--minutes", *minutes,
          help.empty() ? "Match length in minutes (the whole match, two halves)" : help)
      ->check(FiniteRange(0.01, 120.0));
}

CLI::Option* AddThreadsFlag(CLI::App* cmd, int* threads) {
  return cmd->add_option("--threads", *threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
}

CLI::Option* AddMatchFlag(CLI::App* cmd, std::vector<std::string>* settings) {
  return cmd
      ->add_option("--match", *settings,
                   "Match condition KEY=VALUE (repeatable), e.g. field=vsss or "
                   "camera.position_noise=0.002; `pitchlab conditions` lists every key")
      ->allow_extra_args(false)  // one assignment per --match, never a positional
      ->type_name("KEY=VALUE");
}

CLI::Option* AddSetFlag(CLI::App* cmd, std::vector<std::string>* assignments) {
  return cmd
      ->add_option("--set", *assignments,
                   "Set any config KEY (dotted, e.g. tune.budget_games=200, "
                   "tournament.entrants='[\"chaser\", \"wall\"]') to a TOML VALUE "
                   "(repeatable); checked as a file's keys are (`pitchlab run --keys`)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

CLI::Option* AddOutFlag(CLI::App* cmd, std::string* out, const std::string& help) {
  return cmd->add_option("--out", *out, help);
}

CLI::Option* AddJsonFlag(CLI::App* cmd, bool* json, const std::string& help) {
  return cmd->add_flag("--json", *json,
                       help.empty() ? "Print one JSON object instead of text" : help);
}

CLI::Option* AddQuietFlag(CLI::App* cmd, bool* quiet) {
  return cmd->add_flag("--quiet", *quiet, "No progress on stderr");
}

CLI::Option* AddKeepReplaysFlag(CLI::App* cmd, std::string* selection,
                                const std::string& where) {
  return cmd->add_option(
      "--keep-replays", *selection,
      "Keep the replays of these games (index from 0) in " + where +
          ": terms all, none, first:N, jobs:I,J, goals, own_goals, fouls, disallowed, "
          "draws; ',' = or, '+' = and (e.g. 'own_goals,first:2')");
}

}  // namespace pitchlab
