#include "experiments/run/stream/folder_verify.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/text_file.h"
#include "experiments/run/stream/stream_gzip.h"

namespace pitchlab {
namespace {

// Where the run read its specs' relative paths from: the manifest's "specs_folder"
// (the config's folder, relative to the run's), "" (the current directory) without one.
std::string SpecsFolder(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  if (!std::filesystem::exists(path)) return "";
  const auto m = nlohmann::json::parse(ReadTextFile(path, "manifest"), nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("specs_folder") ||
      !m["specs_folder"].is_string()) {
    return "";
  }
  std::error_code ec;
  return (std::filesystem::absolute(dir, ec) / m["specs_folder"].get<std::string>())
      .lexically_normal()
      .string();
}

// The manifest's game count against the stream's (a manifest is written when a run is
// complete, so the two agree for every finished run).
void CheckManifest(const std::string& dir, VerifyReport* report) {
  const std::string path = dir + "/manifest.json";
  if (!std::filesystem::exists(path)) return;
  const auto m = nlohmann::json::parse(ReadTextFile(path, "manifest"), nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("games") ||
      !m["games"].is_object()) {
    report->problems.push_back(path + ": not a pitchlab manifest (no 'games')");
    return;
  }
  const auto& g = m["games"];
  if (!g.value("played", nlohmann::json()).is_number_integer() ||
      !g.value("resumed", nlohmann::json()).is_number_integer()) {
    report->problems.push_back(path +
                               ": 'games.played' and 'games.resumed' must be integers");
    return;
  }
  const std::int64_t total =
      g["played"].get<std::int64_t>() + g["resumed"].get<std::int64_t>();
  if (total != report->games) {
    report->problems.push_back(
        fmt::format("{}: says the run has {} games, its stream holds {} good lines", path,
                    total, report->games));
  }
}

// A folder holding both forms of its stream: the compressed one must be the plain one's
// (else it is stale: compressed before the run was resumed or extended).
void CheckCompressedCopy(const std::string& dir, VerifyReport* report) {
  const std::string gz = dir + "/" + kCompressedStreamFile;
  const std::string plain = dir + "/" + kStreamFile;
  std::error_code ec;
  if (!std::filesystem::exists(gz, ec) || !std::filesystem::exists(plain, ec)) return;
  std::string unpacked;
  try {
    unpacked = GunzipFile(gz);
  } catch (const std::runtime_error& e) {
    report->problems.push_back(e.what());
    return;
  }
  if (unpacked != ReadTextFile(plain, "game stream", unpacked.size() + 1)) {
    report->problems.push_back(fmt::format(
        "{}: is not {} compressed (a stale copy: run `pitchlab compress {}` again)", gz,
        kStreamFile, dir));
  }
}

}  // namespace

FolderVerification VerifyRunFolder(const std::string& target, VerifyOptions options) {
  const bool is_dir = std::filesystem::is_directory(target);
  const std::string dir =
      is_dir ? target : std::filesystem::path(target).parent_path().string();
  FolderVerification v;
  v.stream = is_dir ? FolderStreamPath(target) : target;
  if (!std::filesystem::exists(v.stream)) {
    throw std::runtime_error(
        "'" + target + "' has no " + kStreamFile + " (nor " + kCompressedStreamFile +
        "): nothing to verify (a run's folder keeps its games there; a committed "
        "result keeps them compressed: `pitchlab compress DIR` writes " +
        kCompressedStreamFile + " from " + kStreamFile + ")");
  }
  if (is_dir) {
    options.replay_dir = target + "/replays";
    options.specs_dir = SpecsFolder(target);
    options.finished = std::filesystem::exists(target + "/manifest.json");
  }
  v.report = VerifyStream(v.stream, options);
  if (is_dir) {
    CheckManifest(dir, &v.report);
    CheckCompressedCopy(dir, &v.report);
  }
  return v;
}

}  // namespace pitchlab
