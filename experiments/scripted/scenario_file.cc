#include "experiments/scripted/scenario_file.h"

#include <fmt/format.h>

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

}  // namespace

ScenarioFile ParseScenarioFile(const std::string& text, const std::string& path,
                               const std::vector<std::string>& match_flags) {
  const toml::table root = ParseTomlOrThrow(text, path);
  const TomlSection top(path, root, "");
  top.CheckNoUnknownKeys({"seconds", "kickoff", "seed", "half", "home_spec", "away_spec",
                          "ball", "home", "away", "match"});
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
  return f;
}

ScenarioFile ReadScenarioFile(const std::string& path,
                              const std::vector<std::string>& match_flags) {
  return ParseScenarioFile(ReadTextFile(path, "scenario file", kMaxScenarioFileBytes),
                           path, match_flags);
}

}  // namespace pitchlab
