// Writing a team outside pitchlab: one class deriving from Strategy
// (strategies/core/strategy.h), its parameters declared in a ParamTable
// (strategies/core/params.h) exactly as the built-in teams declare theirs, and one line
// that exports it:
//
//   #include <pitchlab/strategies/foreign/plugin/plugin_sdk.h>
//
// (installed: find_package(pitchlab) and pitchlab::sdk give PREFIX/include; the form
// "strategies/foreign/plugin/plugin_sdk.h" works too, installed and in the tree)
//
//   const pitchlab::ParamTable& MyParams() {
//     static const pitchlab::ParamTable t =
//         pitchlab::ParamTable().Double("speed", 1.5, 0.2, 2.9, "m/s", "cruise speed");
//     return t;
//   }
//   class MyTeam : public pitchlab::Strategy {
//    public:
//     explicit MyTeam(const pitchlab::ParamValues& p) : Strategy(p),
//     speed_(p.GetDouble("speed")) {} void Reset(std::uint64_t seed) override;
//     pitchlab::TeamCommand Decide(const pitchlab::TeamView& view) override;
//     pitchlab::LabelSet Labels() const override;   // optional
//    private:
//     double speed_;
//   };
//   PITCHLAB_EXPORT_TEAM(MyTeam, "one line for `pitchlab strategies`", MyParams())
//
// Built into a shared library (target_link_libraries(team PRIVATE pitchlab::sdk)), it
// plays as `plugin(lib=team.so,speed=2)`. The frame and units of the view are the
// built-in teams' (engine/team.h: metres, radians, seconds; every team attacks +x).
// Labels() must not depend on parameter values: pitchlab reads them once, from a team
// made with the defaults. The calls the macro exports:
// strategies/foreign/plugin/plugin_abi.h.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "strategies/core/params.h"
#include "strategies/core/strategy.h"
#include "strategies/foreign/library_description.h"
#include "strategies/foreign/plugin/plugin_abi.h"

namespace pitchlab::plugin_sdk {

// One team and the field its views point at.
struct Instance {
  std::unique_ptr<Strategy> team;
  FieldGeometry field;
  bool has_field = false;
};

inline constexpr const char* kOwner = "plugin";

template <class T>
long Describe(const char* summary, const ParamTable& table, char* out, long size) {
  const T probe(table.Defaults(kOwner));
  const std::string text = simurosot::DescribeTable(summary, table, probe.Labels());
  std::snprintf(out, static_cast<std::size_t>(size), "%s", text.c_str());
  return static_cast<long>(text.size());
}

template <class T>
void* Create(const ParamTable& table, const char* values) {
  auto instance = std::make_unique<Instance>();
  instance->team = std::make_unique<T>(simurosot::ReadValuesText(kOwner, table, values));
  return instance.release();
}

inline void Reset(void* p, std::uint64_t seed) {
  static_cast<Instance*>(p)->team->Reset(seed);
}

inline void Decide(void* p, const PluginView* in, TeamCommand* out) {
  auto* instance = static_cast<Instance*>(p);
  if (!instance->has_field) {  // the same field all match
    instance->field = FromPluginField(in->field);
    instance->has_field = true;
  }
  TeamView view = in->view;
  view.field = &instance->field;
  *out = instance->team->Decide(view);
}

inline void Destroy(void* p) { delete static_cast<Instance*>(p); }

}  // namespace pitchlab::plugin_sdk

#define PITCHLAB_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// Exports `Class` (a Strategy with a constructor taking `const ParamValues&`) with a
// one-line `summary` and its ParamTable `table` (an lvalue that outlives the calls).
#define PITCHLAB_EXPORT_TEAM(Class, summary, table)                                   \
  PITCHLAB_PLUGIN_EXPORT int pitchlab_plugin_abi() { return ::pitchlab::kPluginAbi; } \
  PITCHLAB_PLUGIN_EXPORT long pitchlab_plugin_describe(char* out, long size) {        \
    return ::pitchlab::plugin_sdk::Describe<Class>((summary), (table), out, size);    \
  }                                                                                   \
  PITCHLAB_PLUGIN_EXPORT void* pitchlab_plugin_create(const char* values) {           \
    return ::pitchlab::plugin_sdk::Create<Class>((table), values);                    \
  }                                                                                   \
  PITCHLAB_PLUGIN_EXPORT void pitchlab_plugin_reset(void* team, std::uint64_t seed) { \
    ::pitchlab::plugin_sdk::Reset(team, seed);                                        \
  }                                                                                   \
  PITCHLAB_PLUGIN_EXPORT void pitchlab_plugin_decide(                                 \
      void* team, const ::pitchlab::PluginView* view, ::pitchlab::TeamCommand* out) { \
    ::pitchlab::plugin_sdk::Decide(team, view, out);                                  \
  }                                                                                   \
  PITCHLAB_PLUGIN_EXPORT void pitchlab_plugin_destroy(void* team) {                   \
    ::pitchlab::plugin_sdk::Destroy(team);                                            \
  }
