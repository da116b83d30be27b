// Scenario files (`pitchlab scenario FILE.toml`): a scripted start of play -- ball and
// robot poses, held wheel speeds or strategy specs -- for examining the referee on one
// situation. The format (experiments/README.md, "Scenarios"):
//
//   seconds = 3.0          # match time to play (s), > 0, at most one half (300 s)
//   kickoff = "none"       # "none": in play from the poses below; "home"/"away": that
//                          #   team's kick-off placement (poses then optional, ignored)
//   seed = 1               # optional: the run seed of the scenario's one game (its
//                          #   match seed follows the seed contract: scenario_run.h)
//   half = 1               # optional, 1 or 2 (sides change: home attacks -x in half 2)
//   start_seconds = 0.0    # optional: the clock starts this long into the half (s, to
//                          #   the nearest tick; [0, the half's length)): a scenario
//                          #   late in a half plays through its whistle
//   home_spec = "chaser"   # optional: a strategy spec for home robots without wheels
//   away_spec = "idle"     # optional: the same for away
//   [match]                # optional: match conditions, as a run config's [match]
//   physics = "firasim"    #   (experiments/config/match_section.h); `pitchlab scenario
//                          #   --match KEY=VALUE` sets them over the file's
//   [ball]
//   pos = [0.0, 0.0]       # (m), origin at the field centre, home attacks +x in half 1
//   vel = [0.5, 0.0]       # (m/s), optional
//   [[home]]               # exactly 5, robot 0 the goalkeeper (same for [[away]])
//   pos = [-1.0, 0.0]      # (m)
//   heading = 0.0          # (rad), 0 = +x, counter-clockwise
//   vel = [0.0, 0.0]       # (m/s), optional
//   wheels = [0.5, 0.5]    # optional: left, right (m/s), held the whole scenario
//   [[measure]]            # optional, any number: a figure read from the trajectory
//   name = "top_speed"     #   (experiments/scripted/scenario_measure.h)
//   of = "home 1 speed"
//   stat = "at"
//   t = 3.0
//
// A robot with `wheels` is driven by them; the others by the team's spec; a team with
// neither has idle robots. Errors: std::invalid_argument starting "FILE:LINE:COLUMN:"
// with the key, what was wrong and what is allowed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/match_config.h"
#include "engine/team.h"
#include "engine/world_state.h"
#include "experiments/scripted/scenario_measure.h"
#include "strategies/core/registry.h"

namespace pitchlab {

struct ScenarioRobot {
  Vec2 pos;                            // (m)
  double heading = 0.0;                // (rad)
  Vec2 vel;                            // (m/s)
  std::optional<WheelCommand> wheels;  // held (m/s); none: the team's spec drives it
};

struct ScenarioTeam {
  bool robots_given = false;  // [[home]] / [[away]] present
  std::array<ScenarioRobot, kRobotsPerTeam> robots{};
  std::string spec;    // "" = none
  StrategyDefPtr def;  // resolved `spec` (null when none)
};

struct ScenarioFile {
  std::string path;
  double seconds = 0.0;             // (s)
  std::optional<int> kickoff_team;  // none: start in play
  std::uint64_t seed = 1;           // the run seed (scenario_run.h)
  int half = 1;                     // 1 or 2
  double start_seconds = 0.0;       // (s) into the half
  Vec2 ball_pos, ball_vel;          // (m), (m/s)
  std::array<ScenarioTeam, kTeams> teams;
  MatchConfig match;  // the conditions it plays under (half_duration: one half, 300 s)
  std::vector<ScenarioMeasure> measures;  // in file order, names unique
};

// The most match time a scenario may play: one half of the default match (s).
inline constexpr double kMaxScenarioSeconds = 300.0;

// Reads and validates `path` (specs resolved relative to its folder), with
// `match_flags` ("KEY=VALUE", the command line's --match) over its [match] table.
ScenarioFile ReadScenarioFile(const std::string& path,
                              const std::vector<std::string>& match_flags = {});
// The same on `text`; `path` names the file in messages and is the specs' base.
ScenarioFile ParseScenarioFile(const std::string& text, const std::string& path,
                               const std::vector<std::string>& match_flags = {});

}  // namespace pitchlab
