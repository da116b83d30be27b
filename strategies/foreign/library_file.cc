#include "strategies/foreign/library_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "base/fnv1a.h"

namespace pitchlab::simurosot {
namespace {

// What lib= must name, in the words of the strategy that asked.
std::string WhatLibIs(const std::string& what) {
  if (what == "plugin") {
    return "a team built against pitchlab's SDK (a .so made with PITCHLAB_EXPORT_TEAM)";
  }
  if (what == "simurosot") {
    return "a SimuroSot strategy library (.so exporting Create, Strategy, Destroy)";
  }
  return "a team library: a SimuroSot strategy library or a pitchlab plugin (.so)";
}

}  // namespace

std::string LibraryPath(const std::string& lib, const std::string& what) {
  if (lib.empty()) {
    throw std::invalid_argument(what + ": no library given; set lib=PATH to " +
                                WhatLibIs(what));
  }
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(lib, ec);
  if (ec || !std::filesystem::is_regular_file(abs, ec)) {
    throw std::invalid_argument(what + ": library '" + lib +
                                "' does not exist or is not a file (lib=PATH must name " +
                                WhatLibIs(what) + ")");
  }
  return abs.lexically_normal().string();
}

std::string LibraryContentHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the library '" + path + "'");
  std::uint64_t h = kFnv1a64Offset;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = Fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad())
    throw std::runtime_error("error while reading the library '" + path + "'");
  char hex[32];
  std::snprintf(hex, sizeof hex, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace pitchlab::simurosot
