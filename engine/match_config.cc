#include "engine/match_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "base/number_format.h"
#include "engine/match_config_fields.h"

namespace pitchlab {
namespace {

// `a` (named `a_key`) must be below `limit`, described as `limit_text`.
void RequireBelow(const char* a_key, double a, double limit,
                  const std::string& limit_text) {
  if (!(a < limit)) {
    throw std::invalid_argument("match config: " + std::string(a_key) + " = " +
                                FormatDouble(a) + " does not fit the field; it must be " +
                                "less than " + limit_text + " (" + FormatDouble(limit) +
                                " m)");
  }
}

// The parts of the field must fit inside its walls (each alone is in its range already).
void ValidateGeometry(const FieldGeometry& f) {
  RequireBelow("field.goal_width", f.goal_width, f.width, "field.width");
  RequireBelow("field.goal_area_width", f.goal_area_width, f.width, "field.width");
  RequireBelow("field.penalty_area_width", f.penalty_area_width, f.width, "field.width");
  const double half_length = f.HalfLength(), half_width = f.HalfWidth();
  RequireBelow("field.goal_area_depth", f.goal_area_depth, half_length,
               "field.length / 2");
  RequireBelow("field.penalty_area_depth", f.penalty_area_depth, half_length,
               "field.length / 2");
  RequireBelow("field.penalty_spot_distance", f.penalty_spot_distance, half_length,
               "field.length / 2");
  RequireBelow("field.free_ball_spot_from_goal_line", f.free_ball_spot_from_goal_line,
               half_length, "field.length / 2");
  RequireBelow("field.free_ball_spot_from_side_wall", f.free_ball_spot_from_side_wall,
               half_width, "field.width / 2");
  RequireBelow("field.centre_circle_radius", f.centre_circle_radius,
               std::min(half_length, half_width), "half the smaller of length and width");
  // A corner triangle must leave wall on both sides of the goal mouth and along x.
  RequireBelow("field.corner_triangle", f.corner_triangle,
               std::min(half_length, 0.5 * (f.width - f.goal_width)),
               "the wall beside the goal, (field.width - field.goal_width) / 2");
}

}  // namespace

std::int64_t MatchConfig::TicksPerHalf() const {
  return static_cast<std::int64_t>(std::llround(half_duration * decision_hz));
}

void ValidateMatchConfig(const MatchConfig& c) {
  for (const MatchField& f : MatchFields()) {
    if (!f.IsNumber()) continue;  // the preset's name is only read when it is set
    const double v = std::get<double>(GetMatchField(c, f));
    if (!f.InRange(v)) {
      throw std::invalid_argument("match config: " + f.key + " = " + FormatDouble(v) +
                                  " is out of range; allowed: " + f.Allowed());
    }
  }
  if (c.TicksPerHalf() < 1) {
    throw std::invalid_argument(
        "match config: half_duration * decision_hz = " +
        FormatDouble(c.half_duration * c.decision_hz) +
        " is out of range; allowed: >= 1 tick per half (half_duration in s, decision_hz "
        "in Hz)");
  }
  ValidateGeometry(c.field);
}

}  // namespace pitchlab
