// What the input fuzzer feeds (input_fuzz.cc): each target takes one mutated input and
// either accepts it or throws; the fuzzer judges the exception.
#pragma once

#include <string>
#include <vector>

namespace pitchlab::fuzz {

struct Target {
  const char* name;
  std::vector<std::string> seeds;  // well-formed inputs the mutations start from
  // Parses or loads `input` the way pitchlab does; throws on anything invalid.
  void (*run)(const std::string& input, const std::string& work_dir);
  // Redoes the checksum of a mutated input (replays, stream lines), so that the
  // mutation reaches the checks behind it; null when there is none.
  std::string (*reseal)(const std::string& input);
};

// The targets: configs, specs, params files, replays, stream records.
std::vector<Target> Targets();

}  // namespace pitchlab::fuzz
