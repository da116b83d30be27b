#include "base/paths.h"

#include <filesystem>

namespace pitchlab {

std::string PathInBase(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (base_dir.empty() || path.empty() || p.is_absolute()) return path;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

std::string BaseDirOf(const std::string& file) {
  if (file.empty()) return "";
  return std::filesystem::absolute(std::filesystem::path(file))
      .lexically_normal()
      .parent_path()
      .string();
}

}  // namespace pitchlab
