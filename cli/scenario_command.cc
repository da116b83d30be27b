// `pitchlab scenario FILE.toml [--json] [--replay FILE] [--match KEY=VALUE]...`: plays
// a scripted situation (experiments/scripted/scenario_file.h; experiments/README.md,
// "Scenarios") under its match conditions (the file's [match], the flags over it; the
// ones off their defaults are printed, and in --json as "conditions") with a
// referee that remembers nothing from before it, and prints every call the referee
// makes: tick, time, kind, team, the rule that made it, the restart and whose it is
// (and a free ball's spot), the score after it, own-goal and disallowed flags. With
// --json one object {"scenario", "seconds", "calls": [...], "score": [h, a], "stats":
// {"home", "away"} (as `pitchlab match --json` has them), "ticks", "hash"}. With
// [[measure]] tables their figures follow: text "N measure(s)" then "NAME  VALUE UNIT"
// lines, JSON "measures": [{"name", "value", "unit"}].
// Deterministic: the same file prints the same bytes.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "engine/match_config_fields.h"
#include "engine/replay_calls.h"
#include "experiments/metrics/team_stats_json.h"
#include "experiments/scripted/scenario_run.h"

namespace pitchlab {
namespace {

struct ScenarioOptions {
  std::string file;
  std::string replay;
  bool json = false;
  std::vector<std::string> match;  // --match KEY=VALUE over the file's [match]
};

// The conditions off their defaults, "key=value" (none: the default conditions).
std::vector<std::string> Conditions(const ScenarioFile& f) {
  std::vector<std::string> out;
  for (const MatchConditionChange& c : ChangedMatchConditions(f.match))
    out.push_back(c.field->key + "=" + c.value);
  return out;
}

const char* StartText(const ScenarioFile& f) {
  if (!f.kickoff_team) return "in play";
  return *f.kickoff_team == kHome ? "home kick-off" : "away kick-off";
}

void PrintText(const ScenarioFile& f, const ScenarioOutcome& out,
               const std::vector<CallEntry>& calls) {
  const ReplayHeader& h = out.replay.header;
  std::cout << fmt::format("scenario {}: {} s ({} ticks) from {}, half {}, seed {}\n",
                           f.path, f.seconds, out.replay.ticks.size(), StartText(f),
                           f.half, f.seed);
  const std::vector<std::string> conditions = Conditions(f);
  if (!conditions.empty())
    std::cout << fmt::format("match conditions: {}\n", fmt::join(conditions, ", "));
  std::cout << fmt::format("home: {}\naway: {}\n", h.home_name, h.away_name);
  std::cout << fmt::format("{} call(s)\n", calls.size());
  for (const CallEntry& c : calls) std::cout << "  " << CallText(c) << "\n";
  if (out.result.forfeit) {
    std::cout << fmt::format("{} forfeited at tick {}: {}\n",
                             out.result.forfeit->team == kHome ? "home" : "away",
                             out.result.forfeit->tick, out.result.forfeit->reason);
  }
  std::cout << fmt::format("final score {} - {}\nmatch hash {:016x}\n",
                           out.result.score[0], out.result.score[1], out.result.hash);
  if (out.measures.empty()) return;
  std::size_t width = 0;
  for (const MeasuredFigure& m : out.measures) width = std::max(width, m.name.size());
  std::cout << fmt::format("{} measure(s)\n", out.measures.size());
  for (const MeasuredFigure& m : out.measures) {
    std::cout << fmt::format("  {:<{}}  {:.4g}{}\n", m.name, width, m.value,
                             m.unit.empty() ? "" : " " + m.unit);
  }
}

void PrintJson(const ScenarioFile& f, const ScenarioOutcome& out,
               const std::vector<CallEntry>& calls) {
  nlohmann::ordered_json j;
  j["scenario"] = f.path;
  j["seconds"] = f.seconds;
  j["ticks"] = out.replay.ticks.size();
  // Only when some condition is not the default's: the output of a default scenario
  // stays what it was.
  nlohmann::ordered_json conditions = nlohmann::ordered_json::object();
  for (const MatchConditionChange& c : ChangedMatchConditions(f.match))
    conditions[c.field->key] = c.value;
  if (!conditions.empty()) j["conditions"] = conditions;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CallEntry& c : calls) list.push_back(CallJson(c));
  j["calls"] = list;
  j["score"] = {out.result.score[0], out.result.score[1]};
  j["stats"] = {{"home", TeamStatsJson(out.result.stats.team[kHome])},
                {"away", TeamStatsJson(out.result.stats.team[kAway])}};
  j["hash"] = fmt::format("{:016x}", out.result.hash);
  // Only with [[measure]] tables: the output of other scenarios stays what it was.
  if (!out.measures.empty()) {
    nlohmann::ordered_json measures = nlohmann::ordered_json::array();
    for (const MeasuredFigure& m : out.measures)
      measures.push_back({{"name", m.name}, {"value", m.value}, {"unit", m.unit}});
    j["measures"] = measures;
  }
  if (out.result.forfeit) {
    j["forfeit"] = {{"team", out.result.forfeit->team},
                    {"tick", out.result.forfeit->tick},
                    {"reason", out.result.forfeit->reason}};
  }
  std::cout << j.dump(2) << "\n";
}

int RunScenarioCommand(const ScenarioOptions& o) {
  const ScenarioFile f = ReadScenarioFile(o.file, o.match);
  const ScenarioOutcome out = RunScenario(f);
  const std::vector<CallEntry> calls = CallsOf(out.replay.ticks, f.match.field);
  if (!o.replay.empty()) WriteReplay(out.replay, o.replay, WriteTarget::kAlsoDevice);
  if (o.json) {
    PrintJson(f, out, calls);
  } else {
    PrintText(f, out, calls);
    if (!o.replay.empty()) std::cout << "replay written to " << o.replay << "\n";
  }
  return 0;
}

}  // namespace

CommandRunner AddScenarioCommand(CLI::App& app) {
  auto o = std::make_shared<ScenarioOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scenario",
      "Play a scripted situation from a TOML file (ball and robot poses, held wheels or "
      "specs) and list every referee call: rule, restart, score, flags");
  // No CLI::ExistingFile: the reader's error names the file and what is wrong.
  cmd->add_option("file", o->file, "Scenario file (experiments/README.md, Scenarios)")
      ->required();
  AddJsonFlag(cmd, &o->json,
              "Print one JSON object {calls, score, stats, ...} instead of text");
  AddMatchFlag(cmd, &o->match)
      ->description(
          "Play under match condition KEY=VALUE (repeatable; over the file's [match]), "
          "e.g. --match physics=firasim ('pitchlab conditions' lists them)");
  cmd->add_option("--replay", o->replay,
                  "Write the scenario's replay to this file (read by 'pitchlab replay' "
                  "and 'pitchlab view')");
  return [o] { return RunScenarioCommand(*o); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("scenario", 20, AddScenarioCommand);
}  // namespace

}  // namespace pitchlab
