#include "experiments/scripted/scenario_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/number_format.h"
#include "base/paths.h"
#include "base/text_file.h"
#include "base/toml_section.h"
#include "engine/match_config.h"
#include "experiments/config/match_section.h"

namespace pitchlab {
namespace {

constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;
const char* const kTeamKeys[kTeams] = {"home", "away"};
const char* const kSpecKeys[kTeams] = {"home_spec", "away_spec"};

// A pair of finite numbers `[a, b]` at `key`; nullopt when absent.
std::optional<Vec2> Pair(const TomlSection& s, const std::string& key, const char* unit) {
  if (!s.Has(key)) return std::nullopt;
  const std::vector<double> v = s.Doubles(key);
  if (v.size() != 2) {
    throw std::invalid_argument(s.At(key) + fmt::format("must be an array of 2 numbers "
                                                        "[x, y] ({}), got {} number(s)",
                                                        unit, v.size()));
  }
  return Vec2{v[0], v[1]};
}

Vec2 RequiredPair(const TomlSection& s, const std::string& key, const char* what) {
  const std::optional<Vec2> v = Pair(s, key, what);
  if (!v) {
    throw std::invalid_argument(s.Where(key) + ": missing required key '" + s.Path(key) +
                                "' (" + what + ")");
  }
  return *v;
}

// Inside the walls, or inside a goal box (beyond a goal line only within the goal's
// width): what the physics can hold. Centres only: a body placed against a wall is
// pushed out by the physics.
void CheckOnField(const TomlSection& s, const std::string& key, Vec2 p,
                  const FieldGeometry& f) {
  const double x_max = f.HalfLength() + f.goal_depth;
  const bool in_field = std::abs(p.x) <= f.HalfLength() && std::abs(p.y) <= f.HalfWidth();
  const bool in_goal = std::abs(p.x) <= x_max && std::abs(p.y) <= f.HalfGoalWidth();
  if (in_field || in_goal) return;
  throw std::invalid_argument(
      s.At(key) +
      fmt::format("({}, {}) is off the field; allowed: |x| <= {} m and |y| <= {} m, or "
                  "inside a goal: |x| <= {} m and |y| <= {} m (field {} {} x {} m, "
                  "origin at the centre)",
                  FormatDouble(p.x), FormatDouble(p.y), FormatDouble(f.HalfLength()),
                  FormatDouble(f.HalfWidth()), FormatDouble(x_max),
                  FormatDouble(f.HalfGoalWidth()), f.name, FormatDouble(f.length),
                  FormatDouble(f.width)));
}

void ReadRobots(const TomlSection& top, int team, bool poses_required,
                const FieldGeometry& field, double max_wheel, ScenarioTeam& out) {
  const std::string key = kTeamKeys[team];
  const std::vector<const toml::table*> tables = top.Tables(key);
  if (tables.empty()) {
    if (poses_required) {
      throw std::invalid_argument(top.Where(key) + ": missing [[" + key +
                                  "]] tables: kickoff = \"none\" starts "
                                  "from the given poses, so give all " +
                                  std::to_string(kRobotsPerTeam) +
                                  " robots (robot 0 the goalkeeper)");
    }
    return;
  }
  if (tables.size() != kRobotsPerTeam) {
    throw std::invalid_argument(
        top.At(key) + fmt::format("[[{}]] must list exactly {} robots (robot 0 the "
                                  "goalkeeper), got {}",
                                  key, kRobotsPerTeam, tables.size()));
  }
  out.robots_given = true;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    const TomlSection s(top.file(), *tables[r], fmt::format("{}[{}]", key, r));
    s.CheckNoUnknownKeys({"pos", "heading", "vel", "wheels"});
    ScenarioRobot& robot = out.robots[r];
    if (poses_required) {
      robot.pos = RequiredPair(s, "pos", "the robot's position [x, y] in m");
      if (!s.Has("heading")) {
        throw std::invalid_argument(s.Where("heading") + ": missing required key '" +
                                    s.Path("heading") + "' (the robot's heading in rad)");
      }
    } else if (const auto p = Pair(s, "pos", "m")) {
      robot.pos = *p;
    }
    if (s.Has("pos")) CheckOnField(s, "pos", robot.pos, field);
    robot.heading = s.Double("heading", 0.0, -100.0, 100.0);
    if (const auto v = Pair(s, "vel", "m/s")) robot.vel = *v;
    if (const auto w = Pair(s, "wheels", "left, right in m/s")) {
      if (std::abs(w->x) > max_wheel || std::abs(w->y) > max_wheel) {
        throw std::invalid_argument(
            s.At("wheels") +
            fmt::format("[{}, {}] exceeds the wheel speed limit; allowed: "
                        "each in [-{}, {}] m/s",
                        FormatDouble(w->x), FormatDouble(w->y), FormatDouble(max_wheel),
                        FormatDouble(max_wheel)));
      }
      robot.wheels = WheelCommand{w->x, w->y};
    }
  }
}

// Who drives which robot: wheels, else the spec; a team with neither is idle.
void CheckDrivers(const TomlSection& top, int team, const ScenarioTeam& t) {
  int held = 0;
  for (const ScenarioRobot& r : t.robots) held += r.wheels ? 1 : 0;
  const std::string spec_key = kSpecKeys[team];
  if (t.def && held == kRobotsPerTeam) {
    throw std::invalid_argument(top.At(spec_key) + "drives no robot: every [[" +
                                kTeamKeys[team] + "]] robot has wheels; remove " +
                                spec_key +
                                " or the wheels of the robots it should drive");
  }
  if (!t.def && held > 0 && held < kRobotsPerTeam) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      if (t.robots[r].wheels) continue;
      throw std::invalid_argument(
          top.Where(kTeamKeys[team]) + ": key '" + kTeamKeys[team] + "[" +
          std::to_string(r) + "].wheels': missing: some " + kTeamKeys[team] +
          " robots have wheels and there is no " + spec_key +
          " to drive the others; allowed: wheels on every robot, a " + spec_key +
          " for the robots without (" + spec_key +
          " = \"idle\" keeps them still), or "
          "neither (all idle)");
    }
  }
}

// The keys each stat needs besides name, of, stat and the optional per.
std::vector<std::string> StatKeys(MeasureStat stat) {
  switch (stat) {
    case MeasureStat::kAt:
      return {"t"};
    case MeasureStat::kTimeToFraction:
      return {"fraction", "t"};
    case MeasureStat::kDeceleration:
      return {"from", "to"};
    case MeasureStat::kKeptAfterReversal:
      return {"after"};
    case MeasureStat::kMax:
    case MeasureStat::kKeptAtReversal:
      return {};
  }
  return {};
}

std::size_t IndexIn(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) -
                                  names.begin());
}

// "ball SIGNAL", "home N SIGNAL" or "away N SIGNAL" into `m`.
void ReadSubject(const TomlSection& s, ScenarioMeasure& m) {
  m.of = s.RequiredString("of",
                          "\"ball SIGNAL\" or \"home N SIGNAL\" / \"away N "
                          "SIGNAL\", N = 0..4");
  std::vector<std::string> words;
  std::string word;
  for (const char c : m.of + " ") {
    if (c != ' ') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  const std::string signals = fmt::format("{}", fmt::join(MeasureSignalNames(), ", "));
  const auto bad = [&](const std::string& what) {
    return std::invalid_argument(s.At("of") + what + "; allowed: \"ball SIGNAL\" or " +
                                 "\"home N SIGNAL\" / \"away N SIGNAL\" (N = 0.." +
                                 std::to_string(kRobotsPerTeam - 1) + ", SIGNAL one of " +
                                 signals + "); got '" + m.of + "'");
  };
  const bool ball = !words.empty() && words[0] == "ball";
  if (words.size() != (ball ? 2u : 3u)) throw bad("not a subject and a signal");
  if (!ball) {
    if (words[0] != "home" && words[0] != "away") throw bad("unknown subject");
    m.team = words[0] == "home" ? kHome : kAway;
    if (words[1].size() != 1 || words[1][0] < '0' || words[1][0] >= '0' + kRobotsPerTeam)
      throw bad("unknown robot '" + words[1] + "'");
    m.robot = words[1][0] - '0';
  }
  const std::size_t signal = IndexIn(MeasureSignalNames(), words.back());
  if (signal == MeasureSignalNames().size())
    throw bad("unknown signal '" + words.back() + "'");
  m.signal = static_cast<MeasureSignal>(signal);
  if (ball && m.signal == MeasureSignal::kTurnRate)
    throw bad("the ball's turn rate is not recorded");
}

std::vector<ScenarioMeasure> ReadMeasures(const TomlSection& top, double seconds) {
  std::vector<ScenarioMeasure> out;
  const std::vector<const toml::table*> tables = top.Tables("measure");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const TomlSection s(top.file(), *tables[i], fmt::format("measure[{}]", i));
    ScenarioMeasure m;
    m.name = s.RequiredString("name", "the figure's label");
    for (const char c : m.name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' &&
          c != '-') {
        throw std::invalid_argument(s.At("name") +
                                    "allowed: letters, digits, '_', '.' and '-'; got '" +
                                    m.name + "'");
      }
    }
    for (const ScenarioMeasure& before : out) {
      if (before.name == m.name) {
        throw std::invalid_argument(s.At("name") + "'" + m.name +
                                    "' names an earlier measure too; names must be "
                                    "unique");
      }
    }
    ReadSubject(s, m);
    if (!s.Has("stat")) {
      throw std::invalid_argument(
          s.Where("stat") + ": missing required key '" + s.Path("stat") + "' (one of " +
          fmt::format("{}", fmt::join(MeasureStatNames(), ", ")) + ")");
    }
    m.stat = static_cast<MeasureStat>(
        IndexIn(MeasureStatNames(), s.Choice("stat", "", MeasureStatNames())));
    std::vector<std::string> allowed = {"name", "of", "stat", "per"};
    const std::vector<std::string> needed = StatKeys(m.stat);
    allowed.insert(allowed.end(), needed.begin(), needed.end());
    s.CheckNoUnknownKeys(allowed);
    for (const std::string& key : needed) {
      if (!s.Has(key)) {
        throw std::invalid_argument(
            s.Where(key) + ": missing required key '" + s.Path(key) + "' (stat '" +
            MeasureStatNames()[static_cast<int>(m.stat)] + "' needs " +
            fmt::format("{}", fmt::join(needed, ", ")) + ")");
      }
    }
    // Times within the scenario: a figure past its end would read its last tick.
    m.t = s.Double("t", 0.0, 0.0, seconds);
    m.from = s.Double("from", 0.0, 0.0, seconds);
    m.to = s.Double("to", 0.0, 0.0, seconds);
    m.after = s.Double("after", 0.0, 0.0, seconds);
    m.fraction = s.Double("fraction", 0.0, 0.0, 1.0);
    if (m.stat == MeasureStat::kDeceleration && !(m.to > m.from)) {
      throw std::invalid_argument(s.At("to") + "must be later than 'from' (" +
                                  FormatDouble(m.from) + " s); got " +
                                  FormatDouble(m.to) + " s");
    }
    if (s.Has("per")) {
      m.per = s.Double("per", 0.0, -1e9, 1e9);
      if (m.per == 0.0)
        throw std::invalid_argument(s.At("per") +
                                    "must not be 0 (the figure is divided by it)");
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

ScenarioFile ParseScenarioFile(const std::string& text, const std::string& path,
                               const std::vector<std::string>& match_flags) {
  const toml::table root = ParseTomlOrThrow(text, path);
  const TomlSection top(path, root, "");
  top.CheckNoUnknownKeys({"seconds", "kickoff", "seed", "half", "start_seconds",
                          "home_spec", "away_spec", "ball", "home", "away", "match",
                          "measure"});
  ScenarioFile f;
  f.path = path;
  // The [match] table and the flags over it, as a run's (one half of the default match
  // at most: the scenario's seconds are its length).
  f.match = ReadMatchSection(top, match_flags, kMaxScenarioSeconds / 30.0).match;
  const MatchConfig& match = f.match;
  if (!top.Has("seconds")) {
    throw std::invalid_argument(top.Where("seconds") +
                                ": missing required key 'seconds' "
                                "(match time to play, in s, > 0)");
  }
  f.seconds = top.Double("seconds", 0.0, 0.0, kMaxScenarioSeconds);
  if (!(f.seconds > 0.0)) {
    throw std::invalid_argument(top.At("seconds") + "must be > 0 s (and at most " +
                                FormatDouble(kMaxScenarioSeconds) +
                                " s, one half), got 0");
  }
  if (!top.Has("kickoff")) {
    throw std::invalid_argument(top.Where("kickoff") +
                                ": missing required key 'kickoff' "
                                "(\"none\", \"home\" or \"away\")");
  }
  const std::string kickoff = top.Choice("kickoff", "none", {"none", "home", "away"});
  if (kickoff == "home") f.kickoff_team = kHome;
  if (kickoff == "away") f.kickoff_team = kAway;
  f.seed = static_cast<std::uint64_t>(
      top.Int("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  f.half = static_cast<int>(top.Int("half", 1, 1, 2));
  f.start_seconds = top.Double("start_seconds", 0.0, 0.0, match.half_duration);
  if (f.start_seconds >= match.half_duration) {
    throw std::invalid_argument(top.At("start_seconds") +
                                "must be less than the half's " +
                                FormatDouble(match.half_duration) + " s; got " +
                                FormatDouble(f.start_seconds) + " s");
  }

  const bool poses_required = !f.kickoff_team;
  const toml::table* ball = top.Table("ball");
  if (ball == nullptr && poses_required) {
    throw std::invalid_argument(
        top.Where("ball") +
        ": missing [ball] table: kickoff = "
        "\"none\" starts from the given ball (pos = [x, y] in m)");
  }
  if (ball != nullptr) {
    const TomlSection b(path, *ball, "ball");
    b.CheckNoUnknownKeys({"pos", "vel"});
    if (poses_required) {
      f.ball_pos = RequiredPair(b, "pos", "the ball's position [x, y] in m");
    } else if (const auto p = Pair(b, "pos", "m")) {
      f.ball_pos = *p;
    }
    if (b.Has("pos")) CheckOnField(b, "pos", f.ball_pos, match.field);
    if (const auto v = Pair(b, "vel", "m/s")) f.ball_vel = *v;
  }
  for (int t = 0; t < kTeams; ++t) {
    ScenarioTeam& team = f.teams[t];
    team.spec = top.String(kSpecKeys[t], "");
    if (top.Has(kSpecKeys[t])) {
      if (team.spec.empty()) {
        throw std::invalid_argument(
            top.At(kSpecKeys[t]) +
            "must be a strategy spec, e.g. \"principle\"; got \"\"");
      }
      try {
        team.def = DefineStrategy(team.spec, BaseDirOf(path));
      } catch (const std::exception& e) {
        throw std::invalid_argument(top.At(kSpecKeys[t]) + e.what());
      }
    }
    ReadRobots(top, t, poses_required, match.field, match.robot.max_wheel_speed, team);
    CheckDrivers(top, t, team);
  }
  f.measures = ReadMeasures(top, f.seconds);
  return f;
}

ScenarioFile ReadScenarioFile(const std::string& path,
                              const std::vector<std::string>& match_flags) {
  return ParseScenarioFile(ReadTextFile(path, "scenario file", kMaxScenarioFileBytes),
                           path, match_flags);
}

}  // namespace pitchlab
