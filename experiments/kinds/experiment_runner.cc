#include "experiments/kinds/experiment_runner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "base/folder_lock.h"
#include "base/text_file.h"
#include "engine/match_config_fields.h"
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
  const std::string& command =
      config.result_command.empty() ? config.command : config.result_command;
  r->markdown += fmt::format(
      "{} (kind {}, hash {}). Provenance in manifest.json.\n\n",
      config.path.empty() ? "Command `" + command + "`" : "Config `" + config.path + "`",
      kind, config_hash);
  r->markdown += MatchConditionsMarkdown(config.match);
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
  // The command line as given when one ran it; else (a config run from Python or a
  // test) the command that runs the same config into the same folder.
  m.command = !config.command.empty()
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

// A replay folder the run could not make (or write into) is refused before anything is
// written, not at the first replay.
void CheckReplayFolder(const ReplaySelection& keep, const std::string& dir) {
  const std::string what = "keep_replays '" + keep.text() + "'";
  if (dir.empty()) {
    throw std::invalid_argument(what + " needs a folder for the replays (give one)");
  }
  // The folder itself, or the nearest of its parents that exists.
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::path(dir).lexically_normal();
  std::filesystem::path p = folder;
  while (!p.empty() && !std::filesystem::exists(p, ec) && p != p.parent_path()) {
    p = p.parent_path();
  }
  if (p.empty()) p = ".";
  const std::string where =
      p == folder ? "it" : "'" + p.string() + "', where it would be made,";
  if (!std::filesystem::is_directory(p, ec)) {
    throw std::invalid_argument(what + ": no replay folder '" + dir +
                                "' can be made: " + where + " is not a folder");
  }
  if (access(p.c_str(), W_OK | X_OK) != 0) {
    throw std::invalid_argument(what + ": no replay can be written into '" + dir +
                                "': " + where + " is not writable");
  }
}

// The folders `dir` names that do not exist yet, outermost first (what
// create_directories(dir) is about to make).
std::vector<std::string> MissingFolders(const std::string& dir) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (std::filesystem::path p = std::filesystem::path(dir).lexically_normal();
       !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p.string());
    if (p == p.parent_path()) break;
  }
  return missing;
}

// After a run that ended in an error before its first game: what it made is removed, so
// a refused run leaves no trace. `stream_was_there`: games.jsonl existed before the run
// (then it is never touched). The replay and scratch folders go when empty; the folders
// the run created go after the lock (RemoveEmptyFolders).
void RemoveWhatARefusedRunMade(const std::string& dir, bool stream_was_there) {
  std::error_code ec;
  const std::string stream = dir + "/games.jsonl";
  if (!stream_was_there && std::filesystem::is_regular_file(stream, ec)) {
    // Only its header (or the start of it): no game was recorded.
    std::ifstream in(stream, std::ios::binary);
    std::string header;
    std::getline(in, header);
    if (in.peek() == std::ifstream::traits_type::eof()) {
      in.close();
      std::filesystem::remove(stream, ec);
    }
  }
  for (const char* sub : {"/replays", "/scratch"}) {
    if (std::filesystem::is_directory(dir + sub, ec) &&
        std::filesystem::is_empty(dir + sub, ec)) {
      std::filesystem::remove(dir + sub, ec);
    }
  }
}

// The folders of `made` that are empty, innermost first (the lock released).
void RemoveEmptyFolders(const std::vector<std::string>& made) {
  std::error_code ec;
  for (auto it = made.rbegin(); it != made.rend(); ++it) {
    if (!std::filesystem::is_directory(*it, ec) || !std::filesystem::is_empty(*it, ec))
      return;
    std::filesystem::remove(*it, ec);
  }
}

}  // namespace

std::string MatchConditionsMarkdown(const MatchConfig& match) {
  const auto with_unit = [](const MatchField& f, const std::string& value) {
    return f.unit.empty() ? value : value + " " + f.unit;
  };
  std::vector<std::string> items;
  for (const MatchConditionChange& c : ChangedMatchConditions(match)) {
    const MatchField& f = *c.field;
    if (f.type == MatchFieldType::kPreset) {
      items.push_back(fmt::format("`{}` = {} (default {})", f.key, c.value, c.baseline));
      continue;
    }
    items.push_back(
        fmt::format("`{}` = {} ({} {})", f.key, with_unit(f, c.value),
                    c.preset.empty() ? "default" : "the " + c.preset + " preset's",
                    with_unit(f, c.baseline)));
  }
  if (items.empty()) return "";
  std::string out = "Match conditions other than the defaults (`pitchlab conditions`): ";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + ".\n\n";
}

RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  // Wall time is measured for the manifest only; it never reaches a result.
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::ordered_json resolved = ResolvedConfigJson(config);
  RunContext ctx = config.Context(options.out_dir, options.threads, options.progress);
  ctx.replay_dir = options.replay_dir;
  if (!config.keep_replays.SelectsNothing()) {
    CheckReplayFolder(config.keep_replays,
                      !options.replay_dir.empty() ? options.replay_dir
                      : options.out_dir.empty()   ? ""
                                                  : options.out_dir + "/replays");
  }
  if (options.out_dir.empty()) {
    // Nothing written: the kind's outputs are only returned.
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
  // Every check that can refuse the run was made when the config was read (the kinds'
  // Read and Check, kind_of.h) and by ResolvedConfigJson above: nothing is written
  // before this point. Should a kind's run still end in an error before its first game
  // (a replay folder that cannot be made), what it made here goes again.
  const std::vector<std::string> made = MissingFolders(options.out_dir);
  const bool stream_was_there = std::filesystem::exists(options.out_dir + "/games.jsonl");
  std::optional<FolderLock> lock;  // one run per folder at a time
  KindOutput k;
  try {
    std::filesystem::create_directories(options.out_dir);
    lock.emplace(options.out_dir);
    RemoveStaleTempFiles(options.out_dir);  // what a killed run left half-written
    k = config.kind->Run(*config.section, ctx);
  } catch (...) {
    if (lock) RemoveWhatARefusedRunMade(options.out_dir, stream_was_there);
    lock.reset();  // its file goes with it
    RemoveEmptyFolders(made);
    throw;
  }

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
