// nlohmann::json's exception messages without their library prefix: "[json.exception.
// out_of_range.403] key 'modes' not found" reads as "key 'modes' not found", for
// messages that name the file and say what was wrong in pitchlab's own words.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pitchlab {

inline std::string JsonErrorText(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const std::size_t end =
      what.starts_with("[json.exception.") ? what.find("] ") : std::string::npos;
  return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace pitchlab
