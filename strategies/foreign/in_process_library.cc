// isolate=none: a private copy of the library file, dlopen'ed into this process
// (strategies/foreign/team_library.h).
//
// dlopen returns the same handle for a path (or file) already loaded, so each instance
// copies the file to a path of its own first, loads the copy, and deletes it at once
// (the loaded mapping lives on; nothing is left on disk even if the run is killed).
#include <filesystem>
#include <memory>
#include <string>

#include "strategies/foreign/library_entry.h"
#include "strategies/foreign/scratch_dir.h"
#include "strategies/foreign/team_library.h"

namespace pitchlab::simurosot {
namespace {

class InProcessLibrary : public TeamLibrary {
 public:
  explicit InProcessLibrary(const LibraryOptions& options)
      : path_(options.path), block_(std::make_unique<host::Block>()) {
    const std::filesystem::path dir = MakeScratchDir("library");
    const std::filesystem::path copy = dir / std::filesystem::path(path_).filename();
    std::error_code ec;
    std::filesystem::copy_file(path_, copy, ec);
    if (ec) {
      RemoveScratchDir(dir);
      throw TeamFailure("cannot copy the library '" + path_ + "': " + ec.message());
    }
    const std::string why = OpenLibrary(copy.string(), path_, &lib_);
    RemoveScratchDir(dir);
    if (!why.empty()) throw TeamFailure(why);
    *block_ = host::Block{};
  }
  ~InProcessLibrary() override {
    // A plugin's team object survives a failed call intact (its C++ exception unwound
    // cleanly): delete it before unloading the copy, or every such forfeit leaks it. A
    // SimuroSot library that failed gets no Destroy (team_library.h).
    if (lib_.plugin && lib_.team != nullptr) {
      ServeCommand(host::kDestroy, lib_, block_.get());
    }
    CloseLibrary(&lib_);
  }

  host::Block& block() override { return *block_; }
  void Call(host::Command command) override {
    if (ServeCommand(command, lib_, block_.get()) != host::kOk) {
      block_->message[host::kMessageSize - 1] = '\0';
      throw TeamFailure(block_->message);
    }
  }
  void Destroy() override {
    // after the game: a failure changes nothing (team_library.h)
    ServeCommand(host::kDestroy, lib_, block_.get());
  }

 private:
  std::string path_;
  LibraryEntry lib_;
  std::unique_ptr<host::Block> block_;
};

}  // namespace

std::unique_ptr<TeamLibrary> LoadInProcess(const LibraryOptions& options) {
  return std::make_unique<InProcessLibrary>(options);
}

}  // namespace pitchlab::simurosot
