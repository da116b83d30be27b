#include "engine/match_config_fields.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "base/number_format.h"
#include "base/parse_number.h"
#include "base/suggest.h"
#include "engine/physics_preset.h"
#include "engine/referee/referee_config.h"

namespace pitchlab {
namespace {

double ParseBound(std::string_view text, std::string_view key) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  // Non-finite accepted: an open-ended range may be declared with inf.
  const std::optional<double> v = ParseDouble(text, NonFinite::kAccept);
  if (!v) {
    throw std::logic_error("match field " + Quote(key) + ": bad range bound " +
                           Quote(text));
  }
  return *v;
}

// An entry from its declaration. `range` is written as users read it: "[lo, hi]",
// "(lo, hi]", "[lo, hi)" or "(lo, hi)". Declaration mistakes are programming errors.
MatchField Declare(std::string key, std::string_view range, std::string unit,
                   std::string help) {
  MatchField f;
  f.key = std::move(key);
  f.unit = std::move(unit);
  f.help = std::move(help);
  const std::size_t comma = range.find(',');
  if (range.size() < 5 || comma == std::string_view::npos ||
      (range.front() != '[' && range.front() != '(') ||
      (range.back() != ']' && range.back() != ')')) {
    throw std::logic_error("match field " + Quote(f.key) + ": bad range " + Quote(range));
  }
  f.min_open = range.front() == '(';
  f.max_open = range.back() == ')';
  f.min = ParseBound(range.substr(1, comma - 1), f.key);
  f.max = ParseBound(range.substr(comma + 1, range.size() - comma - 2), f.key);
  if (!(f.min < f.max) || f.help.empty()) {
    throw std::logic_error("match field " + Quote(f.key) +
                           ": needs min < max and a help");
  }
  return f;
}

MatchField Entry(std::string key, double& (*member)(MatchConfig&), std::string_view range,
                 std::string unit, std::string help) {
  MatchField f = Declare(std::move(key), range, std::move(unit), std::move(help));
  f.number = member;
  return f;
}

MatchField Entry(std::string key, int& (*member)(MatchConfig&), std::string_view range,
                 std::string unit, std::string help) {
  MatchField f = Declare(std::move(key), range, std::move(unit), std::move(help));
  f.type = MatchFieldType::kInteger;
  f.integer = member;
  return f;
}

MatchField FieldPresetEntry() {
  MatchField f;
  f.key = "field";
  f.type = MatchFieldType::kPreset;
  f.help = "field preset: sets every field.* value (explicit field.* keys override it)";
  f.preset_names = +[] { return FieldPresetNames(); };
  f.preset_member = +[](MatchConfig& c) -> std::string& { return c.field.name; };
  f.apply_preset =
      +[](MatchConfig& c, const std::string& name) { c.field = FieldPreset(name); };
  return f;
}

MatchField PhysicsPresetEntry() {
  MatchField f;
  f.key = "physics";
  f.type = MatchFieldType::kPreset;
  f.help =
      "physics preset: sets every robot.* and ball.* value (explicit keys override it): "
      "simurosot_2005 (the 2005 simulator), firasim (FIRA's platform since 2020)";
  f.preset_names = PhysicsPresetNames;
  f.preset_member = +[](MatchConfig& c) -> std::string& { return c.physics; };
  f.apply_preset = +[](MatchConfig& c, const std::string& name) {
    const PhysicsParams p = PhysicsPreset(name);
    c.robot = p.robot;
    c.ball = p.ball;
    c.physics = name;
  };
  f.omit_at_default = true;
  return f;
}

MatchField Later(MatchField f) {
  f.omit_at_default = true;
  return f;
}

MatchField Choice(std::string key, int (*get)(const MatchConfig&),
                  void (*set)(MatchConfig&, int),
                  const void* (*member)(const MatchConfig&),
                  std::vector<std::string> choices, std::string help) {
  MatchField f;
  f.key = std::move(key);
  f.type = MatchFieldType::kChoice;
  f.choices = std::move(choices);
  f.get_choice = get;
  f.set_choice = set;
  f.choice_member = member;
  f.help = std::move(help);
  return f;
}

// The key is the member's path in MatchConfig, so the two cannot disagree.
// clang-format off
#define PITCHLAB_MEMBER(path) #path, +[](MatchConfig& c) -> auto& { return c.path; }
// An enum member: read and written by its index, and its address.
#define PITCHLAB_CHOICE(path)                                                    \
  #path, +[](const MatchConfig& c) { return static_cast<int>(c.path); },         \
      +[](MatchConfig& c, int i) { c.path = static_cast<decltype(c.path)>(i); }, \
      +[](const MatchConfig& c) -> const void* { return &c.path; }
// clang-format on

// Ranges: those ValidateMatchConfig always had; the rest (marked "sensible") were
// chosen when the table was made, wide enough for any real league and narrow enough to
// catch a unit mistake (mm for m). Geometry that must fit together (a goal narrower
// than the field, ...) is checked across fields by ValidateMatchConfig.
std::vector<MatchField> FieldEntries() {
  return {
      FieldPresetEntry(),
      // Sensible: every length in (0, 10) m.
      Entry(PITCHLAB_MEMBER(field.length), "(0, 10)", "m", "inside the walls, along x"),
      Entry(PITCHLAB_MEMBER(field.width), "(0, 10)", "m", "inside the walls, along y"),
      Entry(PITCHLAB_MEMBER(field.wall_thickness), "(0, 1)", "m",
            "walls as built, for drawing (physics uses solid blocks behind them)"),
      Entry(PITCHLAB_MEMBER(field.corner_triangle), "(0, 1)", "m",
            "legs of the isosceles corner triangles"),
      Entry(PITCHLAB_MEMBER(field.goal_width), "(0, 10)", "m", "goal mouth, along y"),
      Entry(PITCHLAB_MEMBER(field.goal_depth), "(0, 1)", "m", "goal box behind the line"),
      Entry(PITCHLAB_MEMBER(field.goal_area_width), "(0, 10)", "m",
            "goal area along the goal line"),
      Entry(PITCHLAB_MEMBER(field.goal_area_depth), "(0, 10)", "m",
            "goal area from the goal line into the field"),
      Entry(PITCHLAB_MEMBER(field.penalty_area_width), "(0, 10)", "m",
            "penalty area along the goal line (no arc)"),
      Entry(PITCHLAB_MEMBER(field.penalty_area_depth), "(0, 10)", "m",
            "penalty area from the goal line into the field"),
      Entry(PITCHLAB_MEMBER(field.penalty_spot_distance), "(0, 10)", "m",
            "penalty spot from the goal line"),
      Entry(PITCHLAB_MEMBER(field.free_ball_spot_from_goal_line), "(0, 10)", "m",
            "free-ball spots from the goal lines"),
      Entry(PITCHLAB_MEMBER(field.free_ball_spot_from_side_wall), "(0, 10)", "m",
            "free-ball spots from the side walls"),
      Entry(PITCHLAB_MEMBER(field.centre_circle_radius), "(0, 10)", "m",
            "centre circle radius"),
  };
}

std::vector<MatchField> BodyEntries() {
  return {
      // robot: max_wheel_speed kept; the others had only "> 0" or nothing (sensible).
      Entry(PITCHLAB_MEMBER(robot.size), "(0, 0.5]", "m", "side of the square body"),
      Entry(PITCHLAB_MEMBER(robot.mass), "(0, 10]", "kg", "robot mass"),
      Entry(PITCHLAB_MEMBER(robot.wheel_track), "(0, 0.5]", "m",
            "distance between the wheels"),
      Entry(PITCHLAB_MEMBER(robot.max_wheel_speed), "(0, 10]", "m/s",
            "top speed of each wheel (the straight-line top speed)"),
      Entry(PITCHLAB_MEMBER(robot.linear_tau), "(0, 10]", "s",
            "forward-speed time constant of the motors"),
      Entry(PITCHLAB_MEMBER(robot.angular_tau), "(0, 10]", "s",
            "turn-rate time constant of the motors"),
      Entry(PITCHLAB_MEMBER(robot.traction), "(0, 20]", "",
            "longitudinal force cap / (mass * g)"),
      Entry(PITCHLAB_MEMBER(robot.turn_traction), "(0, 20]", "",
            "torque cap / (mass * g * wheel_track / 2)"),
      Entry(PITCHLAB_MEMBER(robot.lateral_grip), "[0, 20]", "",
            "sideways force cap / (mass * g)"),
      Entry(PITCHLAB_MEMBER(robot.friction), "[0, 10]", "",
            "contact friction against robots and walls"),
      Entry(PITCHLAB_MEMBER(robot.restitution), "[0, 1]", "",
            "robot-robot and robot-wall bounce"),
      // The drive and inertia entries came with the physics presets.
      Later(Choice(PITCHLAB_CHOICE(robot.drive), DriveModelNames(),
                   "motor model: first_order (linear_tau, angular_tau) or torque_limited "
                   "(wheel_force)")),
      Later(Entry(PITCHLAB_MEMBER(robot.wheel_force), "(0, 1000]", "N",
                  "torque_limited: the most force each wheel pushes with (torque / "
                  "radius)")),
      Later(Entry(PITCHLAB_MEMBER(robot.inertia), "[0, 10]", "kg m^2",
                  "moment of inertia about the vertical axis; 0: a uniform square "
                  "body's")),
      // ball: radius kept; rolling_deceleration had ">= 0"; the rest sensible.
      Entry(PITCHLAB_MEMBER(ball.radius), "(0, 0.1)", "m", "ball radius"),
      Entry(PITCHLAB_MEMBER(ball.mass), "(0, 10]", "kg", "ball mass"),
      Entry(PITCHLAB_MEMBER(ball.rolling_deceleration), "[0, 100]", "m/s^2",
            "constant rolling deceleration on the carpet"),
      Entry(PITCHLAB_MEMBER(ball.restitution), "[0, 1]", "",
            "bounce against walls and posts"),
      Entry(PITCHLAB_MEMBER(ball.friction), "[0, 10]", "", "contact friction"),
      // These came with the physics presets.
      Later(Entry(PITCHLAB_MEMBER(ball.robot_restitution), "[0, 1]", "",
                  "bounce against robots (the larger of this and robot.restitution)")),
      Later(Entry(PITCHLAB_MEMBER(ball.stop_speed), "[0, 1]", "m/s",
                  "a ball slower than this stops at once")),
      Later(Entry(PITCHLAB_MEMBER(ball.slide_friction), "[0, 10]", "",
                  "sliding friction on the carpet after a bounce (the ball's spin); 0: "
                  "no spin")),
  };
}

std::vector<MatchField> RefereeAndCameraEntries() {
  return {
      // referee: the rules' own checks (> 0, >= 0, >= 1) with sensible upper bounds;
      // tick counts up to 36000 (10 minutes at 60 Hz).
      // The profile came later (omitted at its default, as the physics preset's keys).
      Later(Choice(PITCHLAB_CHOICE(referee.profile), RefereeProfileNames(),
                   "which referee: laws (the MiroSot laws as written) or fira (FIRA's "
                   "automatic referee, engine/referee/RULES.md)")),
      Entry(PITCHLAB_MEMBER(referee.area_persistence_ticks), "[1, 36000]", "ticks",
            "an area violation must last this long before it is called"),
      Entry(PITCHLAB_MEMBER(referee.stalemate_ball_step), "[0, 0.1]", "m",
            "the ball is still while it moves at most this far per tick"),
      Entry(PITCHLAB_MEMBER(referee.stalemate_time), "(0, 3600]", "s",
            "a still ball for this long is a stalemate (free ball)"),
      Entry(PITCHLAB_MEMBER(referee.wall_pin_distance), "[0, 1]", "m",
            "ball pinned at a wall: within this distance of it..."),
      Entry(PITCHLAB_MEMBER(referee.wall_pin_ticks), "[1, 36000]", "ticks",
            "...with a robot touching it for this long (free ball)"),
      Entry(PITCHLAB_MEMBER(referee.goalkeeper_charge_ticks), "[1, 36000]", "ticks",
            "pushing the goalkeeper in its goal area (touching it or the ball it "
            "touches) this long"),
      Entry(PITCHLAB_MEMBER(referee.charge_ball_distance), "(0, 1]", "m",
            "a ball this near both the goalkeeper and an attacker is pressed on it"),
      Entry(PITCHLAB_MEMBER(referee.charge_squeeze_ticks), "[1, 36000]", "ticks",
            "...for this long: a push through the ball, not a shot's touch"),
      Entry(PITCHLAB_MEMBER(referee.charge_knock_speed), "[0, 10]", "m/s",
            "...or while the goalkeeper is driven back towards its goal this fast"),
      Entry(PITCHLAB_MEMBER(referee.goalkeeper_hold_time), "(0, 3600]", "s",
            "a goalkeeper holding the ball in its goal area longer: penalty kick"),
      Entry(PITCHLAB_MEMBER(referee.goalkeeper_hold_distance), "(0, 1]", "m",
            "the ball within this of the goalkeeper's centre counts as held"),
      Entry(PITCHLAB_MEMBER(referee.disallowed_goal_window), "[0, 60]", "s",
            "a goal this soon after the scorer's own foul is disallowed"),
      Entry(PITCHLAB_MEMBER(referee.restart_state_time), "[0, 60]", "s",
            "how long a restart state is shown before play resumes"),
      // camera: kept.
      Entry(PITCHLAB_MEMBER(camera.position_noise), "[0, 0.1]", "m",
            "std. dev. of Gaussian noise on the x and y teams see"),
      Entry(PITCHLAB_MEMBER(camera.heading_noise), "[0, 1]", "rad",
            "std. dev. of Gaussian noise on the headings teams see"),
      Entry(PITCHLAB_MEMBER(camera.latency_ticks), "[0, 60]", "ticks",
            "teams see the state this many decisions ago"),
  };
}

std::vector<MatchField> TopLevelEntries() {
  return {
      // Kept.
      Entry(PITCHLAB_MEMBER(decision_hz), "[10, 1000]", "Hz",
            "team decisions per second"),
      Entry(PITCHLAB_MEMBER(substeps), "[1, 64]", "", "physics sub-steps per decision"),
      Entry(PITCHLAB_MEMBER(max_closing_per_substep), "(0, 0.05]", "m",
            "more sub-steps when the ball and a robot or a wall could close by more than "
            "this "
            "in one"),
      Entry(PITCHLAB_MEMBER(max_robot_closing_per_substep), "(0, 0.05]", "m",
            "more sub-steps when two robots could close by more than this in one"),
      Entry(PITCHLAB_MEMBER(max_substeps), "[1, 256]", "",
            "cap on the adaptive sub-steps per decision"),
      Entry(PITCHLAB_MEMBER(velocity_iterations), "[1, 100]", "",
            "Box2D velocity solver iterations"),
      Entry(PITCHLAB_MEMBER(position_iterations), "[1, 100]", "",
            "Box2D position solver iterations"),
      Entry(PITCHLAB_MEMBER(half_duration), "(0, 3600]", "s",
            "length of each half, recorded: set only by minutes (M minutes = M * 30 s)"),
      Entry(PITCHLAB_MEMBER(placement_jitter), "[0, 0.05]", "m",
            "restart placements move each robot by up to this in x and y"),
      Entry(PITCHLAB_MEMBER(placement_heading_jitter), "[0, 0.5]", "rad",
            "restart placements turn each robot by up to this"),
      PhysicsPresetEntry(),
  };
}

std::vector<MatchField> StatsEntries() {
  // Distances: sensible, like the other lengths. Definitions: engine/stats_config.h and
  // engine/match_stats.h say what each name means and why the default is the paper's.
  return {
      Entry(PITCHLAB_MEMBER(stats.control_distance), "[0, 1]", "m",
            "a robot this near the ball (centres), nearer than every opponent, controls "
            "it"),
      Entry(PITCHLAB_MEMBER(stats.min_pass_distance), "[0, 10]", "m",
            "the ball must travel this far for a pass"),
      Entry(PITCHLAB_MEMBER(stats.shot_confirm_distance), "[0, 10]", "m",
            "untouched travel on a path into goal that confirms a shot"),
      Entry(PITCHLAB_MEMBER(stats.pin_distance), "[0, 1]", "m",
            "stalemates 'pinning': robots this near the ball (centres) at the call"),
      Choice(PITCHLAB_CHOICE(stats.possession), PossessionDefinitionNames(),
             "possession by: control (nearest within control_distance), last_touch, "
             "nearest_team"),
      Choice(PITCHLAB_CHOICE(stats.passes), PassDefinitionNames(),
             "a pass is a teammate taking: control (of the ball) or touch (next touch)"),
      Choice(PITCHLAB_CHOICE(stats.stalemates), StalemateAttributionNames(),
             "stalemates charged to: pinning (robots within pin_distance), half, nobody"),
  };
}

#undef PITCHLAB_MEMBER
#undef PITCHLAB_CHOICE

// The groups in the order of MatchConfig's members.
std::vector<MatchField> MakeTable() {
  std::vector<MatchField> table;
  for (auto part : {FieldEntries, BodyEntries, RefereeAndCameraEntries, StatsEntries,
                    TopLevelEntries}) {
    for (MatchField& f : part()) table.push_back(std::move(f));
  }
  return table;
}

// The field preset is its group's `name` (nested layouts); the physics preset is a
// top-level key.
bool IsFieldPreset(const MatchField& f) {
  return f.type == MatchFieldType::kPreset && f.key == "field";
}

}  // namespace

std::string_view MatchField::group() const {
  if (IsFieldPreset(*this)) return "field";
  const std::size_t dot = key.find('.');
  return dot == std::string::npos ? std::string_view()
                                  : std::string_view(key).substr(0, dot);
}

std::string_view MatchField::name() const {
  if (IsFieldPreset(*this)) return "name";
  const std::size_t dot = key.find('.');
  return dot == std::string::npos ? std::string_view(key)
                                  : std::string_view(key).substr(dot + 1);
}

bool MatchField::InRange(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::vector<std::string> MatchField::Names() const {
  if (type == MatchFieldType::kPreset) return preset_names();
  return choices;
}

std::string MatchField::Range() const {
  if (IsNamed()) return JoinNames(Names());
  return std::string(min_open ? "(" : "[") + FormatDouble(min) + ", " +
         FormatDouble(max) + (max_open ? ")" : "]");
}

std::string MatchField::Allowed() const {
  const std::string u = unit.empty() ? "" : " (" + unit + ")";
  switch (type) {
    case MatchFieldType::kNumber:
      return "a number in " + Range() + u;
    case MatchFieldType::kInteger:
      return "an integer in " + Range() + u;
    case MatchFieldType::kPreset:
    case MatchFieldType::kChoice:
      return "one of " + Range();
  }
  return "?";
}

const std::vector<MatchField>& MatchFields() {
  static const std::vector<MatchField> table = MakeTable();
  return table;
}

const MatchField* PresetSetting(const MatchField& field) {
  if (field.type == MatchFieldType::kPreset) return nullptr;
  const std::string_view g = field.group();
  if (g == "field") return FindMatchField("field");
  if (g == "robot" || g == "ball") return FindMatchField("physics");
  return nullptr;
}

std::vector<MatchConditionChange> ChangedMatchConditions(const MatchConfig& config) {
  const auto text = [](const MatchField& f, const MatchConfig& c) {
    return FormatMatchField(f, GetMatchField(c, f));
  };
  std::vector<MatchConditionChange> out;
  MatchConfig baseline;  // the defaults, then with the config's presets
  for (const MatchField& preset : MatchFields()) {
    if (preset.type != MatchFieldType::kPreset) continue;
    const std::string name = text(preset, config), was = text(preset, baseline);
    if (name == was) continue;
    out.push_back({&preset, name, was, ""});
    SetMatchField(baseline, preset, MatchFieldValue(name));
  }
  const MatchConfig defaults;
  for (const MatchField& f : MatchFields()) {
    if (f.type == MatchFieldType::kPreset || f.key == "half_duration") continue;
    const std::string now = text(f, config), was = text(f, baseline);
    if (now == was) continue;
    const MatchField* preset = PresetSetting(f);
    const bool of_preset =
        preset != nullptr && text(*preset, config) != text(*preset, defaults);
    out.push_back({&f, now, was, of_preset ? text(*preset, config) : ""});
  }
  return out;
}

bool OmittedFromJson(const MatchConfig& config, const MatchField& field) {
  if (!field.omit_at_default) return false;
  static const MatchConfig defaults;
  // Under another physics preset its robot.* and ball.* keys are written whatever they
  // are (the preset would set them); the physics preset sets nothing else.
  const bool preset_sets = field.group() == "robot" || field.group() == "ball";
  if (preset_sets && config.physics != defaults.physics) return false;
  return GetMatchField(config, field) == GetMatchField(defaults, field);
}

std::vector<std::string> MatchFieldKeys() {
  std::vector<std::string> keys;
  for (const MatchField& f : MatchFields()) keys.push_back(f.key);
  return keys;
}

const MatchField* FindMatchField(std::string_view key) {
  if (key == "field.name") key = "field";
  for (const MatchField& f : MatchFields()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

std::string UnknownMatchFieldHint(std::string_view key) {
  const std::size_t dot = key.find('.');
  const std::string_view group = key.substr(0, dot == std::string_view::npos ? 0 : dot);
  std::vector<std::string> allowed;
  for (const MatchField& f : MatchFields()) {
    if (!group.empty() && f.group() == group && f.type != MatchFieldType::kPreset) {
      allowed.push_back(f.key);
    }
  }
  if (allowed.empty()) {
    for (const MatchField& f : MatchFields()) {
      const std::string g(f.group());
      if (f.group().empty() || f.type == MatchFieldType::kPreset) {
        allowed.push_back(f.key);
      } else if (allowed.empty() || allowed.back() != g + ".*") {
        allowed.push_back(g + ".*");
      }
    }
  }
  return "allowed: " + JoinNames(allowed) + SuggestionSuffix(key, MatchFieldKeys());
}

const MatchField& MatchFieldOrThrow(std::string_view key) {
  if (const MatchField* f = FindMatchField(key)) return *f;
  throw std::invalid_argument("unknown match condition " + Quote(key) + "; " +
                              UnknownMatchFieldHint(key));
}

}  // namespace pitchlab
