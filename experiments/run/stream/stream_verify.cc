#include "experiments/run/stream/stream_verify.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "base/json_error.h"
#include "base/rng.h"
#include "base/seed_streams.h"
#include "engine/match_config_fields.h"
#include "engine/match_config_json.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/replays/kept_replays_check.h"
#include "experiments/run/stream/game_stream.h"
#include "experiments/run/stream/stream_reader.h"

namespace pitchlab {
namespace {

using Json = nlohmann::ordered_json;

// The kept replays are matched to the games of job numbers below this.
constexpr std::int64_t kMaxHashedJobs = std::int64_t{1} << 26;

// The definitions the header names for the specs its lines use: a line names a team as
// the run named it (e.g. "principle(params=best.toml)"), the header also holds what
// that resolved to when the run was made, which is what must be played again (the
// params file may have changed since).
std::map<std::string, std::string> ResolvedSpecs(const Json& run) {
  std::map<std::string, std::string> out;
  if (run.contains("entrants") && run.contains("resolved") &&
      run["entrants"].is_array() && run["resolved"].is_array() &&
      run["entrants"].size() == run["resolved"].size()) {
    for (std::size_t i = 0; i < run["entrants"].size(); ++i) {
      if (run["entrants"][i].is_string() && run["resolved"][i].is_string()) {
        out[run["entrants"][i].get<std::string>()] =
            run["resolved"][i].get<std::string>();
      }
    }
  }
  if (run.contains("against") && run["against"].is_array()) {  // a tuning run
    for (const Json& a : run["against"]) {
      if (a.is_object() && a.contains("spec") && a.contains("resolved") &&
          a["spec"].is_string() && a["resolved"].is_string()) {
        out[a["spec"].get<std::string>()] = a["resolved"].get<std::string>();
      }
    }
  }
  return out;
}

// The match config of encounter `encounter`: the run's, with a sweep point's own
// conditions ("point_match", one object per point; the points are the gauntlet's
// candidates, so encounter e belongs to point e / opponents).
std::shared_ptr<const MatchConfig> EncounterMatch(const Json& run,
                                                  const MatchConfig& base,
                                                  std::int64_t encounter) {
  if (!run.contains("point_match")) return std::make_shared<const MatchConfig>(base);
  const Json& points = run.at("point_match");
  const std::int64_t opponents = static_cast<std::int64_t>(run.at("entrants").size()) -
                                 static_cast<std::int64_t>(points.size());
  if (opponents <= 0)
    throw std::runtime_error("header: 'point_match' does not fit 'entrants'");
  const Json& point = points.at(static_cast<std::size_t>(encounter / opponents));
  MatchConfig m = base;
  for (const auto& [key, value] : point.items()) {
    SetMatchField(m, MatchFieldOrThrow(key), value.get<double>());
  }
  ValidateMatchConfig(m);
  return std::make_shared<const MatchConfig>(m);
}

// The job that wrote `line`, rebuilt from it.
Job JobOf(const Json& line, const Json& run, const MatchConfig& base,
          const std::map<std::string, std::string>& resolved,
          const std::string& specs_dir) {
  Job job;
  job.index = line.at("job").get<std::int64_t>();
  job.encounter = line.at("encounter").get<int>();
  job.pair = line.at("pair").get<std::int64_t>();
  job.side = line.at("side").get<int>();
  job.seed = line.at("seed").get<std::uint64_t>();
  auto entrant = [&](const std::string& spec) {
    const auto it = resolved.find(spec);
    const StrategyDefPtr def =
        DefineStrategy(it != resolved.end() ? it->second : spec, specs_dir);
    return std::make_shared<const Entrant>(Entrant{spec, def});
  };
  job.home = entrant(line.at("home").get<std::string>());
  job.away = entrant(line.at("away").get<std::string>());
  job.match = EncounterMatch(run, base, job.encounter);
  return job;
}

// The value at a dotted key path of `j` ("stats.home.passes"), as JSON text.
std::string ValueAt(const Json& j, const std::string& path) {
  const Json* at = &j;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = std::min(path.find('.', begin), path.size());
    const std::string key = path.substr(begin, dot - begin);
    if (!at->is_object() || !at->contains(key)) return "(none)";
    at = &at->at(key);
    begin = dot + 1;
  }
  return at->dump();
}

// Whether a game line records a forfeit for a time-out (game_stream.h: the one outcome
// that depends on the machine's speed, so playing it again need not reproduce it).
bool TimedOut(const Json& line) {
  return line.contains("forfeit") && line["forfeit"].is_object() &&
         line["forfeit"].contains("reason") && line["forfeit"]["reason"].is_string() &&
         line["forfeit"]["reason"].get<std::string>().find("time limit") !=
             std::string::npos;
}

// The good lines that are the `chosen`-th good lines of the stream (ascending).
std::vector<Json> ReadChosen(const std::string& path,
                             const std::vector<std::int64_t>& chosen) {
  StreamReader reader(path, /*to_the_end=*/true);
  std::vector<Json> lines;
  Json game;
  std::size_t next = 0;
  while (next < chosen.size() && reader.Next(&game)) {
    if (reader.games() - 1 == chosen[next]) {
      lines.push_back(game);
      ++next;
    }
  }
  return lines;
}

}  // namespace

std::vector<std::int64_t> ChooseGames(std::int64_t n, std::int64_t count,
                                      std::uint64_t seed) {
  std::vector<std::int64_t> out;
  if (count >= n) {
    for (std::int64_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  Rng rng(SeedFor(seed, kVerifyStream));
  std::set<std::int64_t> picked;
  for (std::int64_t j = n - count; j < n; ++j) {
    const auto t =
        static_cast<std::int64_t>(rng.Below(static_cast<std::uint64_t>(j) + 1));
    picked.insert(picked.count(t) != 0 ? j : t);
  }
  out.assign(picked.begin(), picked.end());
  return out;
}

VerifyReport VerifyStream(const std::string& path, const VerifyOptions& options) {
  VerifyReport report;
  StreamReader reader(path, /*to_the_end=*/true);
  if (!reader.has_header()) {
    throw std::runtime_error("'" + path +
                             "' has no complete header line: nothing to verify");
  }
  // Every line read, every bad one reported; the good ones against the schedule.
  std::optional<Schedule> schedule;
  std::int64_t schedule_games = 0;
  bool may_end_early = false;
  bool asked = false;
  std::int64_t last_job = -1;
  Json game;
  std::vector<std::string> hashes;  // by job number, for the kept replays
  std::size_t reader_problems = 0;  // those of reader.problems() moved to the report
  auto take_reader_problems = [&] {
    for (; reader_problems < reader.problems().size(); ++reader_problems)
      report.problems.push_back(reader.problems()[reader_problems]);
  };
  while (reader.Next(&game)) {
    take_reader_problems();  // in file order: those of the lines before this one
    const std::int64_t job = game.at("job").get<std::int64_t>();
    if (job < kMaxHashedJobs) {  // a job number far beyond any run's: reported below
      if (job >= static_cast<std::int64_t>(hashes.size()))
        hashes.resize(static_cast<std::size_t>(job) + 1);
      hashes[static_cast<std::size_t>(job)] = game.at("hash").get<std::string>();
    }
    if (!asked && options.schedule_of) {
      asked = true;
      try {
        if (const std::optional<StreamSchedule> s =
                options.schedule_of(reader.header().at("run"), &game)) {
          schedule.emplace(s->Build());
          schedule_games = s->size();
          may_end_early = s->may_end_early;
        }
      } catch (const std::exception& e) {
        report.problems.push_back(
            path + ":1: the header does not define a schedule: " + std::string(e.what()));
      }
    }
    last_job = std::max(last_job, job);
    if (schedule) {
      if (const std::string d = ScheduleDifference(*schedule, schedule_games, game);
          !d.empty()) {
        report.problems.push_back(fmt::format("{}:{}: {}", path, reader.line(), d));
      }
    }
  }
  take_reader_problems();
  report.games = reader.games();
  if (schedule) {
    report.schedule_checked = true;
    report.schedule_games = schedule_games;
    report.schedule_may_end_early = may_end_early;
    if (last_job + 1 < schedule_games && !may_end_early) {
      const std::string missing = fmt::format(
          "{}: the run's schedule has {} games; the stream ends at game {} (games {} to "
          "{} are missing)",
          path, schedule_games, last_job, last_job + 1, schedule_games - 1);
      if (options.finished) {
        report.problems.push_back(missing);
      } else {
        report.notes.push_back(missing + ": an unfinished run (no manifest)");
      }
    }
  }
  if (!schedule && options.replay_of) {
    try {
      if (std::optional<StreamReplayReport> r = options.replay_of(
              reader.header().at("run"), path, {options.specs_dir, options.finished})) {
        report.schedule_checked = r->followed;
        report.schedule_replayed = r->followed;
        report.schedule_games = r->games;
        for (std::string& p : r->problems) report.problems.push_back(std::move(p));
        for (std::string& n : r->notes) report.notes.push_back(std::move(n));
      }
    } catch (const std::exception& e) {
      report.problems.push_back(
          path +
          ":1: the header does not define a run to follow: " + std::string(e.what()));
    }
  }
  if (!options.replay_dir.empty()) {
    KeptReplaysReport kept = CheckKeptReplays(options.replay_dir, hashes);
    report.replays_checked = kept.checked;
    for (std::string& p : kept.problems) report.problems.push_back(std::move(p));
  }
  const Json& run = reader.header().at("run");
  const bool has_seed =
      run.is_object() && run.contains("seed") && run["seed"].is_number_unsigned();
  report.seed = options.seed ? *options.seed
                : has_seed   ? run["seed"].get<std::uint64_t>()
                             : 0;
  const std::vector<std::int64_t> chosen =
      ChooseGames(report.games, options.games, report.seed);
  if (chosen.empty()) return report;
  if (!run.is_object() || !run.contains("match")) {
    report.problems.push_back(path +
                              ":1: the header holds no match config ('run.match'); "
                              "its games cannot be played again");
    return report;
  }
  MatchConfig base = MatchConfigFromJson(run.at("match"));
  // A stream from before the statistics' definitions were recorded was measured by the
  // definitions of its time: verify it by those.
  if (!run.at("match").contains("stats")) base.stats = LegacyStatsConfig();
  const std::map<std::string, std::string> resolved = ResolvedSpecs(run);
  const std::vector<Json> lines = ReadChosen(path, chosen);
  std::vector<Job> jobs;
  try {
    for (const Json& line : lines)
      jobs.push_back(JobOf(line, run, base, resolved, options.specs_dir));
  } catch (const nlohmann::json::exception& e) {  // a header of another build's shape
    report.problems.push_back(
        path + ":1: the header cannot define its games again: " + JsonErrorText(e));
    return report;
  }
  std::size_t k = 0;
  RunBatch(
      static_cast<std::int64_t>(jobs.size()), [&](std::int64_t i) { return jobs[i]; },
      BatchOptions{options.threads, {}, ""},
      [&](const Job& job, const PlayedGame& game) {
        const Json& stored = lines[k++];
        const Json again = GameJson(job, game.result);
        const std::string key = FirstDifference(stored, again);
        const std::string where =
            fmt::format("{}:{}: game {} played again differs at '{}'", path,
                        job.index + 2, job.index, key);
        if (key.empty()) {
          // reproduced
        } else if (TimedOut(stored) || TimedOut(again)) {
          report.notes.push_back(where +
                                 ", but a team timed out in it (a time-out "
                                 "forfeit depends on the machine's speed): not counted");
        } else {
          report.problems.push_back(where + ": stored " + ValueAt(stored, key) +
                                    ", played again " + ValueAt(again, key));
        }
        report.replayed.push_back(job.index);
        return true;
      });
  return report;
}

}  // namespace pitchlab
