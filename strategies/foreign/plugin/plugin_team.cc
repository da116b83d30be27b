// `plugin(lib=team.so, ...its own parameters...)`: a team written in C++ against
// pitchlab's installed SDK (strategies/foreign/plugin/plugin_sdk.h) and built outside
// pitchlab. The library declares its parameter table and labels exactly as a built-in
// team does; they are read when the spec is resolved (library_strategy.h), so its
// parameters are checked, listed (`pitchlab strategies --lib team.so`), tuned and swept
// like a built-in team's, and its labels reach replays and statistics.
//
// It runs like a SimuroSot library (strategies/foreign/simurosot/README.md, Isolation):
// by default in a pitchlab-team-host process of its own, a fresh one for each Reset, so a
// plugin that crashes, exits, throws or hangs past call_timeout forfeits only its game;
// with isolate=none a private dlopen'ed copy per team (its globals its own, but a crash
// ends the run). The view it gets and the command it returns are the built-in teams'
// (engine/team.h); the engine clamps commands as for every team.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <string>

#include "strategies/core/registry.h"
#include "strategies/foreign/library_strategy.h"

namespace pitchlab {
namespace {

constexpr const char* kName = "plugin";

class PluginTeam : public Strategy {
 public:
  PluginTeam(const ParamValues& values,
             std::shared_ptr<const simurosot::LibraryDescription> d)
      : Strategy(values),
        description_(d != nullptr
                         ? std::move(d)
                         : std::make_shared<const simurosot::LibraryDescription>()),
        options_(simurosot::ReadLibraryOptions(values, kName)),
        in_process_(simurosot::ReadInProcess(values, kName)) {}
  ~PluginTeam() override {
    if (library_ != nullptr) library_->Destroy();
  }

  void Reset(std::uint64_t seed) override {
    if (library_ != nullptr) library_->Destroy();
    library_.reset();
    field_ = nullptr;
    calls_ = 0;
    std::unique_ptr<simurosot::TeamLibrary> lib =
        simurosot::StartLibrary(options_, in_process_, *description_, params());
    lib->block().seed = seed;
    lib->Call(simurosot::host::kReset);
    library_ = std::move(lib);
  }

  TeamCommand Decide(const TeamView& view) override {
    if (library_ == nullptr) Reset(0);
    simurosot::host::Block& b = library_->block();
    if (view.field != field_) {  // the field is the same all match: converted once
      b.view.field = ToPluginField(*view.field);
      field_ = view.field;
    }
    b.view.view = view;
    b.view.view.field = nullptr;
    try {
      library_->Call(simurosot::host::kDecide);
    } catch (const TeamFailure&) {
      library_.reset();  // the instance is dead: no Destroy
      throw;
    }
    ++calls_;
    // A NaN or an infinity is no command: clamping it would make up a decision the
    // plugin never made (as for a SimuroSot library, simurosot_team.cc).
    for (std::size_t i = 0; i < b.command.wheels.size(); ++i) {
      const WheelCommand& w = b.command.wheels[i];
      if (std::isfinite(w.left) && std::isfinite(w.right)) continue;
      throw TeamFailure(fmt::format(
          "Decide returned a wheel command that is not a finite number (wheels[{}] = "
          "{{{}, {}}}, call {})",
          i, w.left, w.right, calls_));
    }
    return b.command;
  }

  LabelSet Labels() const override { return description_->labels; }

 private:
  std::shared_ptr<const simurosot::LibraryDescription> description_;
  simurosot::LibraryOptions options_;
  bool in_process_ = false;
  std::unique_ptr<simurosot::TeamLibrary> library_;
  const FieldGeometry* field_ = nullptr;  // the field last converted into the block
  long calls_ = 0;                        // Decide calls since Reset
};

std::unique_ptr<Strategy> MakePlugin(
    const ParamValues& values, std::shared_ptr<const simurosot::LibraryDescription> d) {
  return std::make_unique<PluginTeam>(values, std::move(d));
}

const ParamTable& PluginParams() {
  static const ParamTable table = ParamTable()
                                      .Include(simurosot::LibraryFileParams())
                                      .Include(simurosot::IsolationParams());
  return table;
}

[[maybe_unused]] const bool kRegistered = RegisterStrategy(StrategyInfo{
    kName,
    "a team written in C++ against pitchlab's SDK and built outside it (lib=team.so "
    "and the parameters it declares), in a process of its own by default",
    &PluginParams(),
    [](const ParamValues& values) { return MakePlugin(values, nullptr); },
    [](StrategyDef& def) { simurosot::DeriveLibraryFile(def, kName); },
    [](const StrategyInfo& base, const Spec& spec, const std::string& base_dir) {
      return simurosot::SpecialiseForLibrary(base, spec, base_dir,
                                             simurosot::LibraryKind::kPlugin, MakePlugin);
    }});

}  // namespace
}  // namespace pitchlab
