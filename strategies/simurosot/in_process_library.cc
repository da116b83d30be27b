// isolate=none: a private copy of the library file, dlopen'ed into this process
// (strategies/simurosot/team_library.h).
//
// dlopen returns the same handle for a path (or file) already loaded, so each instance
// copies the file to a path of its own first, loads the copy, and deletes it at once
// (the loaded mapping lives on; nothing is left on disk even if the run is killed).
#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "strategies/scratch_dir.h"
#include "strategies/simurosot/exception_message.h"
#include "strategies/simurosot/team_library.h"

namespace pitchlab::simurosot {
namespace {

// `text` with every `from` replaced by `to` (the copy's path by the library's, so that
// messages name the file the user gave, and are the same in every run).
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

class InProcessLibrary : public TeamLibrary {
 public:
  explicit InProcessLibrary(const LibraryOptions& options) : path_(options.path) {
    const std::filesystem::path dir = MakeScratchDir("library");
    const std::filesystem::path copy = dir / std::filesystem::path(path_).filename();
    std::error_code ec;
    std::filesystem::copy_file(path_, copy, ec);
    if (ec) {
      RemoveScratchDir(dir);
      throw TeamFailure("cannot copy the library '" + path_ + "': " + ec.message());
    }
    dlerror();
    handle_ = dlopen(copy.c_str(), RTLD_NOW | RTLD_LOCAL);
    const char* error = handle_ == nullptr ? dlerror() : nullptr;
    RemoveScratchDir(dir);
    if (handle_ == nullptr) {
      throw TeamFailure(
          "cannot load the library '" + path_ + "': dlopen: " +
          Replaced(error != nullptr ? error : "no error reported", copy.string(), path_));
    }
    create_ = reinterpret_cast<SimuroSotCreateFn>(Resolve(SIMUROSOT_CREATE_SYMBOL));
    strategy_ = reinterpret_cast<SimuroSotStrategyFn>(Resolve(SIMUROSOT_STRATEGY_SYMBOL));
    destroy_ = reinterpret_cast<SimuroSotDestroyFn>(Resolve(SIMUROSOT_DESTROY_SYMBOL));
  }
  ~InProcessLibrary() override {
    if (handle_ != nullptr) dlclose(handle_);
  }

  Environment& env() override { return env_; }
  void Create() override { Call("Create", create_); }
  void Strategy() override { Call("Strategy", strategy_); }
  void Destroy() override {
    try {
      Call("Destroy", destroy_);
    } catch (const TeamFailure&) {
      // after the game: changes nothing (team_library.h)
    }
  }

 private:
  void* Resolve(const char* symbol) {
    void* fn = dlsym(handle_, symbol);
    if (fn == nullptr) {
      dlclose(handle_);
      handle_ = nullptr;
      throw TeamFailure("the library '" + path_ + "' has no symbol '" + symbol +
                        "'; a SimuroSot library exports Create, Strategy and Destroy "
                        "with C linkage (extern \"C\")");
    }
    return fn;
  }

  // The library's C++ exceptions become TeamFailure (the same words as the host's).
  void Call(const char* what, void (*fn)(Environment*)) {
    try {
      fn(&env_);
    } catch (...) {
      throw TeamFailure(CurrentExceptionMessage(what));
    }
  }

  std::string path_;
  void* handle_ = nullptr;
  SimuroSotCreateFn create_ = nullptr;
  SimuroSotStrategyFn strategy_ = nullptr;
  SimuroSotDestroyFn destroy_ = nullptr;
  Environment env_{};
};

}  // namespace

std::unique_ptr<TeamLibrary> LoadInProcess(const LibraryOptions& options) {
  return std::make_unique<InProcessLibrary>(options);
}

}  // namespace pitchlab::simurosot
