// One opened team library and the calls on it -- a SimuroSot library (Create/Strategy/
// Destroy, optionally a parameter table and labels: sdk/simurosot_api.h) or a native
// C++ plugin (strategies/foreign/plugin/plugin_abi.h). The same code serves the calls in
// pitchlab-team-host (isolate=process) and in pitchlab's own process (isolate=none),
// so both give the same games and the same messages.
#pragma once

#include <string>

#include "strategies/foreign/host_protocol.h"
#include "strategies/foreign/plugin/plugin_abi.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

namespace pitchlab::simurosot {

struct LibraryEntry {
  void* handle = nullptr;
  bool plugin = false;  // which of the two sets below is filled
  // SimuroSot (the last four optional: null when not exported)
  SimuroSotCreateFn create = nullptr;
  SimuroSotStrategyFn strategy = nullptr;
  SimuroSotDestroyFn destroy = nullptr;
  SimuroSotParamsFn params = nullptr;
  SimuroSotSetParamFn set_param = nullptr;
  SimuroSotLabelsFn labels = nullptr;
  SimuroSotCurrentLabelsFn current_labels = nullptr;
  // plugin
  PitchlabPluginDescribeFn describe = nullptr;
  PitchlabPluginCreateFn plugin_create = nullptr;
  PitchlabPluginResetFn plugin_reset = nullptr;
  PitchlabPluginDecideFn plugin_decide = nullptr;
  PitchlabPluginDestroyFn plugin_destroy = nullptr;
  void* team = nullptr;  // the plugin's team, between kCreate and kDestroy
};

// dlopen's `file` (RTLD_NOW | RTLD_LOCAL) and finds its entry points: a plugin when it
// exports pitchlab_plugin_abi, else a SimuroSot library. "" on success, else why not,
// naming `shown` (the path the user gave; `file` may be a private copy).
std::string OpenLibrary(const std::string& file, const std::string& shown,
                        LibraryEntry* out);
void CloseLibrary(LibraryEntry* lib);

// Serves `command` on `block` (host_protocol.h); kOk, or kThrew / kLoadFailed with
// the reason in block->message. A crash or hang is not caught here.
unsigned char ServeCommand(unsigned char command, LibraryEntry& lib, host::Block* block);

}  // namespace pitchlab::simurosot
