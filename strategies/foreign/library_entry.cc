#include "strategies/foreign/library_entry.h"

#include <dlfcn.h>

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/parse_number.h"
#include "strategies/foreign/exception_message.h"
#include "strategies/foreign/library_description.h"

namespace pitchlab::simurosot {
namespace {

void SetMessage(host::Block* block, const std::string& text) {
  std::snprintf(block->message, host::kMessageSize, "%s", text.c_str());
}

template <typename Fn>
Fn Symbol(void* handle, const char* name) {
  return reinterpret_cast<Fn>(dlsym(handle, name));
}

std::string Missing(const std::string& shown, const char* symbol, bool plugin) {
  return "the library '" + shown + "' has no symbol '" + symbol + "'; " +
         (plugin ? "a pitchlab plugin exports its entry points with PITCHLAB_EXPORT_TEAM "
                   "(strategies/foreign/plugin/plugin_sdk.h)"
                 : "a SimuroSot library exports Create, Strategy and Destroy with C "
                   "linkage (extern \"C\")");
}

std::string OpenPlugin(const std::string& shown, LibraryEntry* lib) {
  auto abi = Symbol<PitchlabPluginAbiFn>(lib->handle, PITCHLAB_PLUGIN_ABI_SYMBOL);
  if (abi() != kPluginAbi) {
    return "the library '" + shown +
           "' was built against pitchlab headers of plugin "
           "ABI " +
           std::to_string(abi()) + "; this pitchlab loads ABI " +
           std::to_string(kPluginAbi) + ": rebuild it against this installation";
  }
  lib->plugin = true;
  lib->describe =
      Symbol<PitchlabPluginDescribeFn>(lib->handle, PITCHLAB_PLUGIN_DESCRIBE_SYMBOL);
  lib->plugin_create =
      Symbol<PitchlabPluginCreateFn>(lib->handle, PITCHLAB_PLUGIN_CREATE_SYMBOL);
  lib->plugin_reset =
      Symbol<PitchlabPluginResetFn>(lib->handle, PITCHLAB_PLUGIN_RESET_SYMBOL);
  lib->plugin_decide =
      Symbol<PitchlabPluginDecideFn>(lib->handle, PITCHLAB_PLUGIN_DECIDE_SYMBOL);
  lib->plugin_destroy =
      Symbol<PitchlabPluginDestroyFn>(lib->handle, PITCHLAB_PLUGIN_DESTROY_SYMBOL);
  if (!lib->describe || !lib->plugin_create || !lib->plugin_reset ||
      !lib->plugin_decide || !lib->plugin_destroy) {
    return Missing(shown, PITCHLAB_PLUGIN_DECIDE_SYMBOL, true);
  }
  return "";
}

std::string OpenSimuroSot(const std::string& shown, LibraryEntry* lib) {
  lib->create = Symbol<SimuroSotCreateFn>(lib->handle, SIMUROSOT_CREATE_SYMBOL);
  lib->strategy = Symbol<SimuroSotStrategyFn>(lib->handle, SIMUROSOT_STRATEGY_SYMBOL);
  lib->destroy = Symbol<SimuroSotDestroyFn>(lib->handle, SIMUROSOT_DESTROY_SYMBOL);
  if (lib->create == nullptr) return Missing(shown, SIMUROSOT_CREATE_SYMBOL, false);
  if (lib->strategy == nullptr) return Missing(shown, SIMUROSOT_STRATEGY_SYMBOL, false);
  if (lib->destroy == nullptr) return Missing(shown, SIMUROSOT_DESTROY_SYMBOL, false);
  lib->params = Symbol<SimuroSotParamsFn>(lib->handle, SIMUROSOT_PARAMS_SYMBOL);
  lib->set_param = Symbol<SimuroSotSetParamFn>(lib->handle, SIMUROSOT_SET_PARAM_SYMBOL);
  lib->labels = Symbol<SimuroSotLabelsFn>(lib->handle, SIMUROSOT_LABELS_SYMBOL);
  lib->current_labels =
      Symbol<SimuroSotCurrentLabelsFn>(lib->handle, SIMUROSOT_CURRENT_LABELS_SYMBOL);
  if (lib->params != nullptr && lib->set_param == nullptr) {
    return Missing(shown, SIMUROSOT_SET_PARAM_SYMBOL, false) +
           "; a library that exports SimuroSotParams must export it too";
  }
  return "";
}

std::vector<std::string> NameList(const char* const* names) {
  std::vector<std::string> out;
  for (; names != nullptr && *names != nullptr; ++names) out.emplace_back(*names);
  return out;
}

// A SimuroSot library's C tables in the description format.
std::string DescribeSimuroSot(const LibraryEntry& lib) {
  std::string out = "kind\tsimurosot\n";
  for (const SimuroSotParam* p = lib.params ? lib.params() : nullptr;
       p != nullptr && p->name != nullptr; ++p) {
    const std::string type = p->type != nullptr ? p->type : "";
    const std::string def = type == "bool" ? (p->default_value != 0 ? "true" : "false")
                            : type == "int"
                                ? std::to_string(static_cast<long long>(p->default_value))
                                : ExactNumber(p->default_value);
    out += ParamLine(p->name, type, def, p->min, p->max, p->unit ? p->unit : "",
                     p->tunable != 0 && type != "bool", false, p->help ? p->help : "");
  }
  if (const SimuroSotLabelNames* names = lib.labels ? lib.labels() : nullptr) {
    out += LabelLines("mode", NameList(names->modes)) +
           LabelLines("role", NameList(names->roles));
  }
  return out;
}

// Every "NAME=VALUE" of block->text through SimuroSotSetParam; "" or why not.
std::string SetSimuroSotParams(const LibraryEntry& lib, const std::string& text) {
  std::size_t from = 0;
  while (lib.set_param != nullptr && from < text.size()) {
    std::size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(from, end - from);
    from = end + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = line.substr(0, eq), value = line.substr(eq + 1);
    const std::optional<double> v = value == "true"    ? 1.0
                                    : value == "false" ? 0.0
                                                       : ParseDouble(value);
    if (!v) {
      return "SimuroSotSetParam takes a number; the value of " + name + " is '" + value +
             "'";
    }
    if (lib.set_param(name.c_str(), *v) != 0) {
      return "SimuroSotSetParam refused " + name + " = " + value;
    }
  }
  return "";
}

std::uint8_t Label(int index) {
  return index >= 0 && index < kNoLabel ? static_cast<std::uint8_t>(index) : kNoLabel;
}

void Call(unsigned char command, LibraryEntry& lib, host::Block* block) {
  Environment* env = &block->env;
  switch (command) {
    case host::kDescribe: {
      const std::string d = lib.plugin ? std::string() : DescribeSimuroSot(lib);
      if (lib.plugin) {
        if (lib.describe(block->text, static_cast<long>(host::kTextSize)) >=
            static_cast<long>(host::kTextSize)) {
          throw std::length_error("its description is longer than 64 KiB");
        }
      } else {
        std::snprintf(block->text, host::kTextSize, "%s", d.c_str());
      }
      return;
    }
    case host::kCreate:
      if (lib.plugin) {
        lib.team = lib.plugin_create(block->text);
        return;
      }
      if (const std::string why = SetSimuroSotParams(lib, block->text); !why.empty()) {
        throw std::invalid_argument(why);
      }
      lib.create(env);
      return;
    case host::kStrategy: {
      lib.strategy(env);
      block->command = TeamCommand{};
      if (lib.current_labels == nullptr) return;
      int mode = -1;
      int roles[SIMUROSOT_PLAYERS_PER_SIDE] = {-1, -1, -1, -1, -1};
      lib.current_labels(env, &mode, roles);
      block->command.mode = Label(mode);
      for (int i = 0; i < kRobotsPerTeam; ++i) block->command.roles[i] = Label(roles[i]);
      return;
    }
    case host::kReset:
      lib.plugin_reset(lib.team, block->seed);
      return;
    case host::kDecide:
      lib.plugin_decide(lib.team, &block->view, &block->command);
      return;
    default:
      if (!lib.plugin) {
        lib.destroy(env);
      } else if (lib.team != nullptr) {
        void* team = lib.team;
        lib.team = nullptr;
        lib.plugin_destroy(team);
      }
  }
}

}  // namespace

std::string OpenLibrary(const std::string& file, const std::string& shown,
                        LibraryEntry* out) {
  dlerror();
  out->handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (out->handle == nullptr) {
    const char* e = dlerror();
    std::string why = e != nullptr ? e : "no error reported";
    for (std::size_t at = why.find(file); at != std::string::npos && file != shown;
         at = why.find(file, at + shown.size())) {
      why.replace(at, file.size(), shown);  // the same words in every run
    }
    return "cannot load the library '" + shown + "': dlopen: " + why;
  }
  const std::string why = dlsym(out->handle, PITCHLAB_PLUGIN_ABI_SYMBOL) != nullptr
                              ? OpenPlugin(shown, out)
                              : OpenSimuroSot(shown, out);
  if (!why.empty()) CloseLibrary(out);
  return why;
}

void CloseLibrary(LibraryEntry* lib) {
  if (lib->handle != nullptr) dlclose(lib->handle);
  *lib = LibraryEntry{};
}

unsigned char ServeCommand(unsigned char command, LibraryEntry& lib, host::Block* block) {
  try {
    Call(command, lib, block);
  } catch (...) {
    SetMessage(block, CurrentExceptionMessage(host::CommandName(command)));
    return host::kThrew;
  }
  return host::kOk;
}

}  // namespace pitchlab::simurosot
