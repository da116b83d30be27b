#include "experiments/run/replays/kept_replays_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "base/parse_number.h"
#include "engine/replay.h"

namespace pitchlab {
namespace {

// N of "job-N.pitchreplay" (N digits only), or -1 for any other name.
std::int64_t JobNumber(const std::string& name) {
  const std::string_view prefix = "job-", suffix = ".pitchreplay";
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return -1;
  const std::optional<std::uint64_t> n = ParseUint64(std::string_view(name).substr(
      prefix.size(), name.size() - prefix.size() - suffix.size()));
  if (!n || *n > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    return -1;
  }
  return static_cast<std::int64_t>(*n);
}

}  // namespace

KeptReplaysReport CheckKeptReplays(const std::string& dir,
                                   const std::vector<std::string>& hashes) {
  KeptReplaysReport report;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return report;
  std::vector<std::string> names;  // sorted: the report's order is the same every time
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const std::int64_t job = JobNumber(name);
    if (job < 0) continue;
    const std::string path = dir + "/" + name;
    ++report.checked;
    if (job >= static_cast<std::int64_t>(hashes.size())) {
      report.problems.push_back(fmt::format("{}: the stream has no game {}", path, job));
      continue;
    }
    if (hashes[static_cast<std::size_t>(job)].empty()) {
      // Its game has no good line (a bad one, reported as such): nothing to match.
      report.problems.push_back(
          fmt::format("{}: game {} has no good line in the stream to match", path, job));
      continue;
    }
    try {
      const Replay replay = ReadReplay(path);
      const std::string hash = fmt::format("{:016x}", replay.match_hash);
      if (hash != hashes[static_cast<std::size_t>(job)]) {
        report.problems.push_back(
            fmt::format("{}: match hash {}, but game {} in the stream "
                        "has hash {}",
                        path, hash, job, hashes[job]));
      }
    } catch (const std::runtime_error& e) {
      report.problems.push_back(e.what());
    }
  }
  return report;
}

}  // namespace pitchlab
