// The C entry points of a native C++ team library (`plugin(lib=team.so)`), as pitchlab
// calls them. A team author never writes these: PITCHLAB_EXPORT_TEAM (strategies/
// plugin_sdk.h) makes them from one Strategy class. pitchlab reaches them through the
// same loader as SimuroSot libraries (strategies/foreign/library_entry.h): in a
// pitchlab-team-host process of its own by default, or a private in-process copy.
//
// The view crosses a process boundary, so it travels as a PluginView: the TeamView
// with its `field` pointer cleared plus the field's numbers (PluginField); the
// library's side of the macro points the view at its own copy again.
//
// Calls (C linkage; C++ exceptions thrown by the team pass through them and forfeit
// its game, as a crash does):
//   int   pitchlab_plugin_abi(void)     kPluginAbi (the headers' layout version)
//   long  pitchlab_plugin_describe(char* out, long size)
//         writes the description text (strategies/foreign/library_description.h:
//         summary, parameter table, label names), NUL-terminated, at most `size`
//         bytes; returns its length (more than size-1: it did not fit)
//   void* pitchlab_plugin_create(const char* values)
//         a new team; `values` is "name=value\n" per declared parameter (spec text)
//   void  pitchlab_plugin_reset(void* team, uint64_t seed)
//   void  pitchlab_plugin_decide(void* team, const PluginView* view, TeamCommand* out)
//   void  pitchlab_plugin_destroy(void* team)
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "engine/field_geometry.h"
#include "engine/team.h"

namespace pitchlab {

// Changes whenever TeamView, TeamCommand, PluginField or the calls change; a library
// built against other headers is refused with both numbers named.
inline constexpr int kPluginAbi = 1;

// FieldGeometry without its std::string (which cannot be shared between processes).
struct PluginField {
  char name[32];
  double length, width, wall_thickness, corner_triangle, goal_width, goal_depth,
      goal_area_width, goal_area_depth, penalty_area_width, penalty_area_depth,
      penalty_spot_distance, free_ball_spot_from_goal_line, free_ball_spot_from_side_wall,
      centre_circle_radius;
};

struct PluginView {
  TeamView view;  // view.field is null here
  PluginField field;
};
static_assert(std::is_trivially_copyable_v<PluginView>);
static_assert(std::is_trivially_copyable_v<TeamCommand>);

inline PluginField ToPluginField(const FieldGeometry& f) {
  PluginField p{};
  std::snprintf(p.name, sizeof p.name, "%s", f.name.c_str());
  p.length = f.length;
  p.width = f.width;
  p.wall_thickness = f.wall_thickness;
  p.corner_triangle = f.corner_triangle;
  p.goal_width = f.goal_width;
  p.goal_depth = f.goal_depth;
  p.goal_area_width = f.goal_area_width;
  p.goal_area_depth = f.goal_area_depth;
  p.penalty_area_width = f.penalty_area_width;
  p.penalty_area_depth = f.penalty_area_depth;
  p.penalty_spot_distance = f.penalty_spot_distance;
  p.free_ball_spot_from_goal_line = f.free_ball_spot_from_goal_line;
  p.free_ball_spot_from_side_wall = f.free_ball_spot_from_side_wall;
  p.centre_circle_radius = f.centre_circle_radius;
  return p;
}

inline FieldGeometry FromPluginField(const PluginField& p) {
  FieldGeometry f;
  f.name = std::string(p.name, strnlen(p.name, sizeof p.name));
  f.length = p.length;
  f.width = p.width;
  f.wall_thickness = p.wall_thickness;
  f.corner_triangle = p.corner_triangle;
  f.goal_width = p.goal_width;
  f.goal_depth = p.goal_depth;
  f.goal_area_width = p.goal_area_width;
  f.goal_area_depth = p.goal_area_depth;
  f.penalty_area_width = p.penalty_area_width;
  f.penalty_area_depth = p.penalty_area_depth;
  f.penalty_spot_distance = p.penalty_spot_distance;
  f.free_ball_spot_from_goal_line = p.free_ball_spot_from_goal_line;
  f.free_ball_spot_from_side_wall = p.free_ball_spot_from_side_wall;
  f.centre_circle_radius = p.centre_circle_radius;
  return f;
}

}  // namespace pitchlab

extern "C" {
using PitchlabPluginAbiFn = int (*)();
using PitchlabPluginDescribeFn = long (*)(char* out, long size);
using PitchlabPluginCreateFn = void* (*)(const char* values);
using PitchlabPluginResetFn = void (*)(void* team, std::uint64_t seed);
using PitchlabPluginDecideFn = void (*)(void* team, const pitchlab::PluginView* view,
                                        pitchlab::TeamCommand* out);
using PitchlabPluginDestroyFn = void (*)(void* team);
}

#define PITCHLAB_PLUGIN_ABI_SYMBOL "pitchlab_plugin_abi"
#define PITCHLAB_PLUGIN_DESCRIBE_SYMBOL "pitchlab_plugin_describe"
#define PITCHLAB_PLUGIN_CREATE_SYMBOL "pitchlab_plugin_create"
#define PITCHLAB_PLUGIN_RESET_SYMBOL "pitchlab_plugin_reset"
#define PITCHLAB_PLUGIN_DECIDE_SYMBOL "pitchlab_plugin_decide"
#define PITCHLAB_PLUGIN_DESTROY_SYMBOL "pitchlab_plugin_destroy"
