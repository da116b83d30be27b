#include "experiments/report/manifest.h"

#include <box2d/box2d.h>
#include <fmt/format.h>
#include <oneapi/tbb/version.h>
#include <sys/utsname.h>
#include <toml++/toml.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <nlopt.hpp>
#include <thread>

namespace pitchlab {
namespace {

// Runs a shell command and returns its stdout, or nullopt when it failed.
bool Capture(const std::string& cmd, std::string* out) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return false;
  char buf[4096];
  std::size_t n;
  out->clear();
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out->append(buf, n);
  return pclose(pipe) == 0;
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string ConfigHash(const nlohmann::ordered_json& resolved) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : resolved.dump()) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return fmt::format("{:016x}", h);
}

nlohmann::ordered_json GitState(const std::string& dir) {
  nlohmann::ordered_json j;
  const std::string git = "git -C " + ShellQuote(dir.empty() ? "." : dir);
  std::string out;
  if (Capture(git + " rev-parse HEAD 2>/dev/null", &out) && out.size() >= 40) {
    j["commit"] = out.substr(0, 40);
    std::string status;
    // From the top of the checkout, results/ aside (see manifest.h).
    if (Capture(
            git +
                " status --porcelain -- \":(top)\" \":(top,exclude)results\" 2>/dev/null",
            &status)) {
      j["dirty"] = !status.empty();
    } else {
      j["dirty"] = "unknown";
    }
  } else {
    j["commit"] = "unknown";
    j["dirty"] = "unknown";
  }
  return j;
}

nlohmann::ordered_json DependencyVersions() {
  nlohmann::ordered_json j;
  // Box2D 2.4.1 reports 2.4.0 here: its b2_version was never bumped for that release.
  j["box2d"] =
      fmt::format("{}.{}.{}", b2_version.major, b2_version.minor, b2_version.revision);
  j["eigen"] = fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                           EIGEN_MINOR_VERSION);
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  j["nlopt"] = fmt::format("{}.{}.{}", major, minor, bugfix);
  j["tbb"] = fmt::format("{}.{}", TBB_VERSION_MAJOR, TBB_VERSION_MINOR);
  j["tomlplusplus"] =
      fmt::format("{}.{}.{}", TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH);
  j["fmt"] = fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
                         FMT_VERSION % 100);
  j["nlohmann_json"] =
      fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                  NLOHMANN_JSON_VERSION_PATCH);
  j["compiler"] = __VERSION__;
  return j;
}

nlohmann::ordered_json MachineInfo() {
  nlohmann::ordered_json j;
  struct utsname u;
  if (uname(&u) == 0) {
    j["system"] = u.sysname;
    j["release"] = u.release;
    j["machine"] = u.machine;
  } else {
    j["system"] = "unknown";
  }
  j["cores"] = std::thread::hardware_concurrency();
  return j;
}

nlohmann::ordered_json ManifestJson(const ManifestInput& in) {
  nlohmann::ordered_json j;
  j["type"] = "pitchlab_manifest";
  j["config_file"] = in.config_path;
  j["config_hash"] = ConfigHash(in.resolved_config);
  j["command"] = in.command;
  if (!in.specs_dir.empty() && !in.out_dir.empty()) {
    std::error_code ec;
    const std::filesystem::path out = std::filesystem::absolute(in.out_dir, ec);
    j["specs_folder"] = std::filesystem::path(in.specs_dir)
                            .lexically_normal()
                            .lexically_relative(out.lexically_normal())
                            .string();
  }
  std::string dir = std::filesystem::path(in.config_path).parent_path().string();
  j["git"] = GitState(dir.empty() ? "." : dir);
  j["seeds"] = in.seeds;
  j["threads"] = {{"requested", in.threads}, {"used", in.threads_used}};
  j["games"] = {{"played", in.games_played}, {"resumed", in.games_resumed}};
  j["wall_seconds"] = in.wall_seconds;
  j["machine"] = MachineInfo();
  j["dependencies"] = DependencyVersions();
  j["files"] = in.files;
  j["config"] = in.resolved_config;
  return j;
}

}  // namespace pitchlab
