#include "strategies/foreign/library_strategy.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "base/paths.h"
#include "strategies/foreign/library_file.h"

namespace pitchlab::simurosot {
namespace {

// The spec's own text for `key` ("" when absent or nested).
std::string ArgText(const Spec& spec, const char* key) {
  const Spec::Arg* a = spec.Find(key);
  return a != nullptr && !a->nested ? a->text : "";
}

const char* KindName(LibraryKind kind) {
  return kind == LibraryKind::kPlugin ? "plugin" : "simurosot";
}

}  // namespace

const ParamTable& LibraryFileParams() {
  static const ParamTable table =
      ParamTable()
          .String("lib", "", "path of the team library (.so); required")
          .FilePath()
          .String("lib_hash", "",
                  "content hash of lib (fnv1a64:16 hex digits), filled in when the spec "
                  "is resolved; give it to insist on that exact file");
  return table;
}

const ParamTable& IsolationParams() {
  static const ParamTable table =
      ParamTable()
          .String("isolate", "process",
                  "process: the library runs in a helper process of its own (crashes, "
                  "hangs and exits forfeit the game); none: in pitchlab's process "
                  "(faster; a crash ends the run)")
          .Double("call_timeout", 1.0, 0.001, 3600.0, "s",
                  "time limit per call with isolate=process (loading and Create: 10 "
                  "times as long); over it, the game is forfeited")
          .Fixed()
          .Int("memory_limit", 1024, 0, 1 << 20, "MB",
               "address-space limit of the library's process with isolate=process (0: "
               "none)")
          .Fixed();
  return table;
}

bool ReadInProcess(const ParamValues& values, const std::string& owner) {
  const std::string& text = values.GetString("isolate");
  if (text == "process") return false;
  if (text == "none") return true;
  throw std::invalid_argument(owner + ": isolate '" + text +
                              "' is not allowed; allowed: process, none");
}

LibraryOptions ReadLibraryOptions(const ParamValues& values, const std::string& owner) {
  LibraryOptions o;
  o.path = LibraryPath(values.GetString("lib"), owner);
  o.call_timeout = values.GetDouble("call_timeout");
  o.memory_limit_mb = values.GetInt("memory_limit");
  return o;
}

void DeriveLibraryFile(StrategyDef& def, const std::string& owner) {
  const std::string path =
      LibraryPath(PathInBase(def.base_dir, def.values.GetString("lib")), owner);
  if (!ReadInProcess(def.values, owner)) TeamHostPath();
  const std::string hash = LibraryContentHash(path);
  const bool pinned = std::find(def.explicit_params.begin(), def.explicit_params.end(),
                                "lib_hash") != def.explicit_params.end();
  if (pinned && def.values.GetString("lib_hash") != hash) {
    throw std::invalid_argument(owner + ": the library '" + path +
                                "' has changed: its content hash is " + hash +
                                ", the spec expects " + def.values.GetString("lib_hash"));
  }
  def.values.Set("lib_hash", hash);
}

LibraryDescription DescribeLibrary(const std::string& path, bool in_process) {
  LibraryOptions options;
  options.path = path;
  std::unique_ptr<TeamLibrary> lib =
      in_process ? LoadInProcess(options) : StartInChild(options);
  lib->Call(host::kDescribe);
  host::Block& b = lib->block();
  b.text[host::kTextSize - 1] = '\0';
  const std::string text = b.text;  // no Destroy: nothing was created
  return ReadLibraryDescription(text, path);
}

std::string SpecForLibrary(const std::string& lib) {
  const std::string path = LibraryPath(lib, "--lib");
  try {
    return std::string(KindName(DescribeLibrary(path, false).kind)) +
           "(lib=" + FormatSpecScalar(path) + ")";
  } catch (const TeamFailure& e) {
    throw std::invalid_argument("--lib: cannot read what the library '" + path +
                                "' declares: " + e.what());
  }
}

std::shared_ptr<const StrategyInfo> SpecialiseForLibrary(const StrategyInfo& base,
                                                         const Spec& spec,
                                                         const std::string& base_dir,
                                                         LibraryKind expected,
                                                         LibraryTeamFactory make) {
  const std::string lib = ArgText(spec, "lib");
  if (lib.empty()) return nullptr;
  const std::string path = LibraryPath(PathInBase(base_dir, lib), base.name);
  std::shared_ptr<const LibraryDescription> d;
  try {
    d = std::make_shared<const LibraryDescription>(
        DescribeLibrary(path, ArgText(spec, "isolate") == "none"));
  } catch (const TeamFailure&) {
    // A library that cannot be loaded (or dies telling) is a team that forfeits its
    // games, at tick 0 with the same reason, like one that fails in Create.
    return nullptr;
  }
  if (d->kind != expected) {
    throw std::invalid_argument(base.name + ": the library '" + path + "' is a " +
                                KindName(d->kind) + " library; play it as " +
                                KindName(d->kind) + "(lib=...)");
  }
  struct Holder {
    ParamTable table;
    StrategyInfo info;
  };
  auto holder = std::make_shared<Holder>();
  holder->table = *base.params;
  for (const ParamSpec& p : d->params) {
    if (holder->table.Find(p.name) != nullptr) {
      throw std::invalid_argument(base.name + ": the library '" + path +
                                  "' declares the parameter '" + p.name + "', which is " +
                                  base.name + "'s own; rename it");
    }
    holder->table.Add(p);
  }
  holder->info = base;
  holder->info.params = &holder->table;
  holder->info.specialise = nullptr;
  if (!d->summary.empty()) holder->info.summary = d->summary;
  holder->info.factory = [d, make](const ParamValues& v) { return make(v, d); };
  return std::shared_ptr<const StrategyInfo>(holder, &holder->info);
}

std::unique_ptr<TeamLibrary> StartLibrary(const LibraryOptions& options, bool in_process,
                                          const LibraryDescription& description,
                                          const ParamValues& values) {
  std::unique_ptr<TeamLibrary> lib =
      in_process ? LoadInProcess(options) : StartInChild(options);
  const std::string text = ValuesText(description.params, values);
  if (text.size() >= host::kTextSize)
    throw TeamFailure("the parameter values exceed 64 KiB");
  std::snprintf(lib->block().text, host::kTextSize, "%s", text.c_str());
  lib->Call(host::kCreate);
  return lib;
}

}  // namespace pitchlab::simurosot
