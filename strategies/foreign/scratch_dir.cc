#include "strategies/foreign/scratch_dir.h"

#include <unistd.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <system_error>

namespace pitchlab {
namespace {

std::mutex& RootMutex() {
  static std::mutex m;
  return m;
}
std::string& Root() {
  static std::string root;
  return root;
}
std::atomic<std::uint64_t> g_serial{0};

}  // namespace

std::string SetScratchRoot(std::string dir) {
  std::lock_guard<std::mutex> lock(RootMutex());
  std::swap(Root(), dir);
  return dir;
}

std::filesystem::path ScratchRoot() {
  std::string root;
  {
    std::lock_guard<std::mutex> lock(RootMutex());
    root = Root();
  }
  if (!root.empty()) return root;
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  return ec ? std::filesystem::path("/tmp") : tmp;
}

std::filesystem::path MakeScratchDir(const std::string& stem) {
  std::error_code ec;
  const std::filesystem::path root = std::filesystem::absolute(ScratchRoot(), ec);
  std::filesystem::create_directories(root, ec);
  if (ec) {
    throw std::runtime_error("cannot create the scratch folder '" + root.string() +
                             "': " + ec.message());
  }
  // pid and a process-wide serial: unique among this process's folders, and among
  // those of other pitchlab processes sharing the root.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path dir =
        root / (stem + "-" + std::to_string(getpid()) + "-" + std::to_string(++g_serial));
    if (std::filesystem::create_directory(dir, ec)) return dir;
    if (ec) {
      throw std::runtime_error("cannot create the scratch folder '" + dir.string() +
                               "': " + ec.message());
    }
  }
  throw std::runtime_error("cannot find a free scratch folder name in '" + root.string() +
                           "'");
}

void RemoveScratchDir(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

}  // namespace pitchlab
