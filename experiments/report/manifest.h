// manifest.json: the provenance of a run. This is the ONLY output file that may differ
// between reruns (wall time, machine, git state); the data and summaries never hold any
// of it, so they stay byte-identical.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pitchlab {

// FNV-1a 64 of the resolved config's compact JSON text, as 16 hex digits.
std::string ConfigHash(const nlohmann::ordered_json& resolved_config);

// {"commit": "<sha>" | "unknown", "dirty": true/false | "unknown"} of the git checkout
// holding `dir`. "dirty" is whether anything outside results/ differs from the commit
// (changed, staged or untracked and not ignored): the committed results are written into
// results/ one after another, and the code that made them is what provenance is about.
nlohmann::ordered_json GitState(const std::string& dir);

// Versions of Box2D, Eigen, NLopt, TBB, toml++, fmt and nlohmann-json, from their
// version macros (Box2D and NLopt: their runtime version calls).
nlohmann::ordered_json DependencyVersions();

// {"system", "release", "machine" (uname), "cores" (hardware threads)}.
nlohmann::ordered_json MachineInfo();

struct ManifestInput {
  std::string config_path;
  nlohmann::ordered_json resolved_config;
  nlohmann::ordered_json seeds;  // the run seed and how game seeds derive from it
  int threads = 0;               // as asked (0 = all cores) ...
  int threads_used = 0;          // ... and what that meant
  double wall_seconds = 0.0;
  std::int64_t games_played = 0, games_resumed = 0;
  std::vector<std::string> files;  // the run's files
  std::string command;             // the command line that ran it
  // The folder the config's paths are read from (its own, absolute; "" for a run with no
  // config file) and the run's output folder: the manifest records the first relative
  // to the second ("specs_folder"), so `pitchlab verify OUT` reads a spec's lib= file
  // where the run did, from any current directory.
  std::string specs_dir, out_dir;
};

nlohmann::ordered_json ManifestJson(const ManifestInput& in);

}  // namespace pitchlab
