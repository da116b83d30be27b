#include "experiments/kinds/experiment_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "base/folder_lock.h"
#include "base/text_file.h"
#include "experiments/kinds/games_csv.h"
#include "experiments/report/manifest.h"
#include "experiments/report/png_export.h"

namespace pitchlab {
namespace {

// summary.json and the head of summary.md: what every kind's report starts with.
void Summarize(const ExperimentConfig& config, const std::string& config_hash,
               const KindOutput& k, RunOutcome* r) {
  const std::string kind = config.kind_name();
  r->summary["type"] = "pitchlab_summary";
  r->summary["name"] = config.name;
  r->summary["kind"] = kind;
  r->summary["title"] = config.title;
  r->summary["config_hash"] = config_hash;
  r->summary[kind] = k.summary;
  r->markdown = "# " + (config.title.empty() ? config.name : config.title) + "\n\n";
  r->markdown += fmt::format("{} (kind {}, hash {}). Provenance in manifest.json.\n\n",
                             config.path.empty() ? "Command `" + config.command + "`"
                                                 : "Config `" + config.path + "`",
                             kind, config_hash);
  r->markdown += k.markdown;
}

// The regular files of the folder, sorted, manifest.json included (written last);
// hidden ones (the lock, temporary files) are not the run's.
std::vector<std::string> FolderFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && !name.starts_with(".")) files.push_back(name);
  }
  if (std::find(files.begin(), files.end(), "manifest.json") == files.end()) {
    files.push_back("manifest.json");
  }
  std::sort(files.begin(), files.end());
  return files;
}

ManifestInput Manifest(const ExperimentConfig& config, const RunOptions& options,
                       const nlohmann::ordered_json& resolved, const RunOutcome& r) {
  ManifestInput m;
  m.config_path = config.path;
  m.resolved_config = resolved;
  m.seeds = config.kind->SeedsJson(*config.section, config.seed);
  m.threads = options.threads;
  m.threads_used = options.threads > 0
                       ? options.threads
                       : static_cast<int>(std::thread::hardware_concurrency());
  m.wall_seconds = r.wall_seconds;
  m.games_played = r.games_played;
  m.games_resumed = r.games_resumed;
  m.files = r.files;
  m.specs_dir = config.path.empty() ? "" : config.base_dir;
  m.out_dir = options.out_dir;
  m.command = config.path.empty()
                  ? config.command
                  : fmt::format("pitchlab run {} --out {} --threads {}", config.path,
                                options.out_dir, options.threads);
  return m;
}

// NAME.png beside every NAME.svg of the run (experiments/report/png_export.h); without
// rsvg-convert, one note and the SVGs alone; an SVG the tool cannot render, a warning.
// The PNG is written as every output file is: a failed write (a full disk, a folder in
// the way) fails the run.
void WritePngs(const std::string& dir,
               const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> svgs;
  for (const auto& [name, text] : files) {
    if (name.ends_with(".svg")) svgs.push_back(name);
  }
  if (svgs.empty()) return;
  const std::string tool = FindRsvgConvert();
  if (tool.empty()) {
    std::cerr << "pitchlab: note: rsvg-convert is not installed (Debian package "
                 "librsvg2-bin), so the plots are SVG only; install it for a PNG beside "
                 "each\n";
    return;
  }
  for (const std::string& svg : svgs) {
    const std::string png = svg.substr(0, svg.size() - 4) + ".png";
    std::string bytes;
    const std::string why = SvgToPngBytes(tool, dir + "/" + svg, &bytes);
    if (!why.empty()) {
      std::cerr << "pitchlab: warning: no " << png << ": " << why
                << " (the SVG is kept)\n";
      continue;
    }
    WriteFileAtomically(dir + "/" + png, bytes);
  }
}

}  // namespace

RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  // Wall time is measured for the manifest only; it never reaches a result.
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::ordered_json resolved = ResolvedConfigJson(config);
  RunContext ctx = config.Context(options.out_dir, options.threads, options.progress);
  ctx.replay_dir = options.replay_dir;
  if (options.out_dir.empty()) {
    // Nothing written: the kind's outputs are only returned.
    if (!config.keep_replays.SelectsNothing() && options.replay_dir.empty()) {
      throw std::invalid_argument("keep_replays '" + config.keep_replays.text() +
                                  "' needs a folder for the replays (give one)");
    }
    const KindOutput k = config.kind->Run(*config.section, ctx);
    RunOutcome r;
    r.games_played = k.games_played;
    r.games_resumed = k.games_resumed;
    r.text = k.text;
    r.console_json = k.console_json;
    Summarize(config, ConfigHash(resolved), k, &r);
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  std::filesystem::create_directories(options.out_dir);
  // One run per folder at a time; what a killed run left half-written goes.
  const FolderLock lock(options.out_dir);
  RemoveStaleTempFiles(options.out_dir);
  const KindOutput k = config.kind->Run(*config.section, ctx);

  RunOutcome r;
  r.out_dir = options.out_dir;
  r.games_played = k.games_played;
  r.games_resumed = k.games_resumed;
  r.text = k.text;
  r.console_json = k.console_json;
  Summarize(config, ConfigHash(resolved), k, &r);
  // This is the one place that writes a result folder's files (the stream and the
  // replays aside, which the runner writes as games are played).
  auto write = [&](const std::string& name, const std::string& text) {
    WriteFileAtomically(options.out_dir + "/" + name, text);
  };
  for (const auto& [name, text] : k.files) write(name, text);
  const std::string stream = options.out_dir + "/games.jsonl";
  if (std::filesystem::exists(stream)) write("games.csv", GamesCsv(stream));
  write("summary.json", r.summary.dump(2) + "\n");
  write("summary.md", r.markdown);
  WritePngs(options.out_dir, k.files);
  r.files = FolderFiles(options.out_dir);
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write("manifest.json",
        ManifestJson(Manifest(config, options, resolved, r)).dump(2) + "\n");
  return r;
}

}  // namespace pitchlab
