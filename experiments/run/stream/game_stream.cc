#include "experiments/run/stream/game_stream.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "base/text_file.h"
#include "experiments/metrics/team_stats_json.h"
#include "experiments/run/stream/stream_gzip.h"
#include "experiments/run/stream/stream_record.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json Header(const nlohmann::ordered_json& run) {
  return {{"type", "pitchlab_games"}, {"version", kStreamVersion}, {"run", run}};
}

}  // namespace

namespace {

struct Difference {
  std::string path;  // "" when equal
  const nlohmann::ordered_json* a = nullptr;
  const nlohmann::ordered_json* b = nullptr;
};

Difference FirstDiff(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
                     const std::string& prefix) {
  const auto child = [&](const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  };
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return {child(it.key()), &it.value(), nullptr};
      Difference d = FirstDiff(it.value(), b.at(it.key()), child(it.key()));
      if (!d.path.empty()) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) return {child(it.key()), nullptr, &it.value()};
    }
    return {};
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      Difference d = FirstDiff(a[i], b[i], fmt::format("{}[{}]", prefix, i));
      if (!d.path.empty()) return d;
    }
    return {};
  }
  if (a == b) return {};
  return {prefix.empty() ? "(top level)" : prefix, &a, &b};
}

// For two strategy specs that differ (resolved specs in run headers): the first
// parameter that differs, in words; a SimuroSot library whose file changed by name.
std::string SpecDifference(const std::string& was, const std::string& now) {
  Spec a, b;
  try {
    a = ParseSpec(was);
    b = ParseSpec(now);
  } catch (const std::invalid_argument&) {
    return "";
  }
  if (a.name != b.name)
    return fmt::format("; it was strategy '{}', now '{}'", a.name, b.name);
  for (const Spec::Arg& arg : a.args) {
    const Spec::Arg* other = b.Find(arg.key);
    const std::string now_value = other != nullptr ? other->ValueText() : "(not given)";
    if (other != nullptr && *other == arg) continue;
    if (arg.key == "lib_hash") {
      const Spec::Arg* lib = b.Find("lib");
      return fmt::format(
          "; the library file '{}' has changed (its content hash was {}, now "
          "{})",
          lib != nullptr ? lib->text : "?", arg.ValueText(), now_value);
    }
    return fmt::format("; parameter '{}' of '{}' was {}, now {}", arg.key, a.name,
                       arg.ValueText(), now_value);
  }
  return "";
}

}  // namespace

std::string FirstDifference(const nlohmann::ordered_json& a,
                            const nlohmann::ordered_json& b, const std::string& prefix) {
  return FirstDiff(a, b, prefix).path;
}

namespace {

// Every key path where `a` and `b` differ, in `a`'s order then `b`'s new keys; arrays
// element by element (a missing element is a null side), so each entry is a leaf.
void AllDiffs(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
              const std::string& prefix, std::vector<Difference>* out) {
  const auto child = [&](const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  };
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) {
        out->push_back({child(it.key()), &it.value(), nullptr});
      } else {
        AllDiffs(it.value(), b.at(it.key()), child(it.key()), out);
      }
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) out->push_back({child(it.key()), nullptr, &it.value()});
    }
    return;
  }
  if (a.is_array() && b.is_array()) {
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
      const std::string at = fmt::format("{}[{}]", prefix, i);
      if (i >= a.size()) {
        out->push_back({at, nullptr, &b[i]});
      } else if (i >= b.size()) {
        out->push_back({at, &a[i], nullptr});
      } else {
        AllDiffs(a[i], b[i], at, out);
      }
    }
    return;
  }
  if (a != b) out->push_back({prefix.empty() ? "(top level)" : prefix, &a, &b});
}

std::string ValueText(const nlohmann::ordered_json* v) {
  return v == nullptr ? "(none)" : v->dump();
}

}  // namespace

std::string GameStream::DifferentRunMessage(const nlohmann::ordered_json& was,
                                            const nlohmann::ordered_json& now) const {
  std::vector<Difference> diffs;
  AllDiffs(was, now, "", &diffs);
  std::string list;
  std::vector<std::string> hinted;  // the appendable lists whose rule was said
  for (const Difference& d : diffs) {
    std::string item;
    const std::string spec =
        d.a != nullptr && d.b != nullptr && d.a->is_string() && d.b->is_string()
            ? SpecDifference(d.a->get<std::string>(), d.b->get<std::string>())
            : "";
    if (!spec.empty()) {
      item = fmt::format("'{}': {}", d.path, spec.substr(2));  // "; it was ..."
    } else {
      item = fmt::format("'{}': {} in the folder, {} in this run", d.path, ValueText(d.a),
                         ValueText(d.b));
    }
    for (const std::string& key : growable_) {
      if (d.path != "run." + key || d.a == nullptr || d.b == nullptr ||
          !d.a->is_number_integer() || !d.b->is_number_integer()) {
        continue;
      }
      item +=
          d.a->get<std::int64_t>() < d.b->get<std::int64_t>()
              ? fmt::format(" (a larger '{}' alone would extend the stored run)", key)
              : fmt::format(" (a run is extended with more {}, never cut to fewer)", key);
    }
    if (d.path.ends_with("match.half_duration")) {
      item += " (seconds per half: minutes M make M * 30)";
    }
    for (const std::string& key : appendable_) {
      const std::string base = "run." + key;
      if ((d.path == base || d.path.starts_with(base + "[")) &&
          std::find(hinted.begin(), hinted.end(), key) == hinted.end()) {
        hinted.push_back(key);
        item += fmt::format(
            " (a run is extended with {0} added at the end of its list; the stored "
            "run's {0} must stay first, unchanged and in order)",
            key);
      }
    }
    list += (list.empty() ? "" : "; ") + item;
  }
  return fmt::format(
      "'{}' holds games of a different run, and this run will not mix them with its "
      "own. {} {} (the folder's run, then this one): {}. Give this run a folder of its "
      "own with --out DIR (--pairs, --minutes, --set and --match make another run, so "
      "a quick look needs its own folder), or delete '{}' to start this run over here",
      path_, diffs.size(), diffs.size() == 1 ? "key differs" : "keys differ", list,
      path_);
}

namespace {

// True when `path` is a regular file holding no complete line, only the start of
// `header_line`: the header write of this run was cut short (a disk full), so nothing
// of value is in it.
bool HoldsOnlyStartOf(const std::string& path, const std::string& header_line) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) ||
      static_cast<std::size_t>(st.st_size) >= header_line.size()) {
    return false;
  }
  const std::string content = ReadTextFile(path, "game stream", header_line.size());
  return content.find('\n') == std::string::npos && header_line.starts_with(content);
}

}  // namespace

GameStream::GameStream(std::string path, const nlohmann::ordered_json& run,
                       std::vector<std::string> growable,
                       std::vector<std::string> appendable,
                       std::function<void()> before_start_over)
    : path_(std::move(path)),
      growable_(std::move(growable)),
      appendable_(std::move(appendable)),
      before_start_over_(std::move(before_start_over)) {
  const nlohmann::ordered_json header = Header(run);
  const std::string header_line = SealRecord(header) + "\n";
  struct stat st {};
  // Only the compressed form (a committed result's, stream_gzip.h): the run resumes
  // from its games, appended to a plain copy (the compressed file is left as it is).
  const std::string compressed = path_ + ".gz";
  if (lstat(path_.c_str(), &st) != 0 && lstat(compressed.c_str(), &st) == 0) {
    WriteFileAtomically(path_, GunzipFile(compressed));
    from_compressed_ = compressed;
  }
  if (lstat(path_.c_str(), &st) != 0 || HoldsOnlyStartOf(path_, header_line)) {
    WriteFileAtomically(path_, header_line);  // the file holds its header or nothing
    fd_ = OpenRegularForAppend(path_);
    return;
  }
  fd_ = OpenRegularForAppend(path_);  // refuses a link or anything but a regular file
  try {
    Resume(header);
  } catch (...) {
    close(fd_);
    fd_ = -1;
    throw;
  }
}

// The bytes of the stream from `offset` on, when they are more than one torn last line
// (a kill mid-write, which holds nothing of value), are copied to PATH.cut-at-line-N
// before the stream is cut there, so that nothing once written is lost; returns that
// file's name, or "" when nothing was worth keeping.
std::string GameStream::KeepCutOff(std::int64_t offset, std::int64_t line) const {
  std::ifstream in(path_, std::ios::binary);
  if (!in.seekg(offset)) throw std::runtime_error("cannot read '" + path_ + "'");
  const std::string tail{std::istreambuf_iterator<char>(in),
                         std::istreambuf_iterator<char>()};
  if (tail.find('\n') == std::string::npos) return "";
  const std::string kept = fmt::format("{}.cut-at-line-{}", path_, line);
  WriteFileAtomically(kept, tail);
  return kept;
}

// Checks the header and the game lines; cuts the file at the first bad one.
void GameStream::Resume(const nlohmann::ordered_json& header) {
  StreamReader reader(path_);
  if (reader.compressed()) {
    throw std::runtime_error(fmt::format(
        "'{}' is gzip-compressed; a run appends to a plain stream. Name it '{}.gz' (a "
        "run then resumes from a plain copy), or decompress it",
        path_, path_));
  }
  if (!reader.has_header()) {
    throw std::runtime_error(fmt::format(
        "'{}' is empty or cut inside its first line, and that is not the start of this "
        "run's header; refusing to touch it (delete it to start over)",
        path_));
  }
  // A run made larger: every difference is a growable key that grew or an appendable
  // list that has new entries at its end.
  bool appended = false;
  std::string grew;
  const bool extends = Extends(reader.header(), header, &grew, &appended);
  if (!extends && !FirstDiff(reader.header(), header, "").path.empty()) {
    throw std::runtime_error(DifferentRunMessage(reader.header(), header));
  }
  nlohmann::ordered_json game;
  while (reader.Next(&game)) ++existing_;
  if (!reader.problem().empty()) {
    const std::string kept = KeepCutOff(reader.good_bytes(), reader.problem_line());
    recovery_ = fmt::format(
        "{}; the {} games before it are kept, the rest are played "
        "again{}",
        reader.problem(), existing_,
        kept.empty() ? "" : " (the lines from there on are kept in '" + kept + "')");
    if (ftruncate(fd_, static_cast<off_t>(reader.good_bytes())) != 0) {
      throw std::runtime_error("cannot cut the bad end off '" + path_ +
                               "': " + std::strerror(errno));
    }
    SyncFile(fd_, path_);
  }
  const std::string side_file = path_ + ".extending";
  if (extends && appended) {
    StartOverKeepingGames(header, reader.header(), reader.good_bytes(), side_file);
  } else if (extends) {
    Extend(header, reader.good_bytes());
  }
  if (extends) extended_ = grew;
  std::error_code ec;
  if (std::filesystem::exists(side_file, ec)) {
    reusable_ = std::make_unique<ReusableGames>(side_file);
    std::string ignored;
    bool ignored_appended = false;
    if (!Extends(reusable_->header(), header, &ignored, &ignored_appended)) {
      throw std::runtime_error(fmt::format(
          "'{}' holds the games of a run that was being extended to another run than "
          "this "
          "one ('{}' differs); finish that extension first (rerun the larger config it "
          "was being "
          "extended to), or move the file away to start this run without them",
          side_file, FirstDiff(reusable_->header(), header, "").path));
    }
    // A resumed extension: the games the stream holds again are no longer to be taken.
    StreamReader written(path_);
    for (nlohmann::ordered_json game; written.Next(&game);) reusable_->Forget(game);
  }
  reader_ = std::make_unique<StreamReader>(path_);
}

bool GameStream::Extends(const nlohmann::ordered_json& was_header,
                         const nlohmann::ordered_json& header, std::string* grew,
                         bool* appended) const {
  nlohmann::ordered_json grown = was_header;
  grew->clear();
  *appended = false;
  if (!grown.contains("run") || !grown["run"].is_object()) return false;
  const nlohmann::ordered_json& run = header.at("run");
  for (const std::string& key : growable_) {
    if (!grown["run"].contains(key)) continue;  // a key this run's kind may leave out
    nlohmann::ordered_json& was = grown["run"][key];
    const nlohmann::ordered_json& now = run.value(key, nlohmann::ordered_json());
    if (was.is_number_integer() && now.is_number_integer() &&
        was.get<std::int64_t>() < now.get<std::int64_t>()) {
      *grew += fmt::format("{}{} {} -> {}", grew->empty() ? "" : ", ", key, was.dump(),
                           now.dump());
      was = now;
    }
  }
  bool said = false;
  for (const std::string& key : appendable_) {
    if (!grown["run"].contains(key)) continue;
    nlohmann::ordered_json& was = grown["run"][key];
    const nlohmann::ordered_json& now = run.value(key, nlohmann::ordered_json());
    if (!was.is_array() || !now.is_array() || was.size() >= now.size()) continue;
    bool prefix = true;
    for (std::size_t i = 0; i < was.size() && prefix; ++i) prefix = was[i] == now[i];
    if (!prefix) continue;
    if (!said) {  // the parallel lists (entrants, their resolved texts) are said once
      *grew += fmt::format("{}{} {} -> {}", grew->empty() ? "" : ", ", key, was.size(),
                           now.size());
      said = true;
    }
    was = now;
    *appended = true;
  }
  return !grew->empty() && FirstDiff(grown, header, "").path.empty();
}

// The stored games are no prefix of the larger run's stream: they move to `side_file`
// (written whole before the stream is touched) and the stream starts over with the
// larger run's header; GameRun writes each stored game again where its turn comes
// (reusable_games.h). A side file left by a kill between the two writes holds these
// same games and is written again.
void GameStream::StartOverKeepingGames(const nlohmann::ordered_json& header,
                                       const nlohmann::ordered_json& was_header,
                                       std::int64_t good_bytes,
                                       const std::string& side_file) {
  std::error_code ec;
  if (std::filesystem::exists(side_file, ec) &&
      ReusableGames(side_file).header() != was_header) {
    throw std::runtime_error(
        fmt::format("'{}' holds the games of an earlier extension that is not finished; "
                    "finish it first "
                    "(rerun the config it was extended to), or move the file away",
                    side_file));
  }
  WriteFileAtomically(side_file, ReadTextFile(path_, "game stream",
                                              static_cast<std::size_t>(good_bytes) + 1)
                                     .substr(0, static_cast<std::size_t>(good_bytes)));
  if (before_start_over_) before_start_over_();
  WriteFileAtomically(path_, SealRecord(header) + "\n");
  close(fd_);  // the old file's; the new one takes its place
  fd_ = -1;
  fd_ = OpenRegularForAppend(path_);
  existing_ = 0;
  renumbered_ = true;
}

// Replaces the header line by `header`'s, keeping the good game lines byte for byte:
// the file becomes what a fresh run of the larger config writes up to its last game.
void GameStream::Extend(const nlohmann::ordered_json& header, std::int64_t good_bytes) {
  const std::string content =
      ReadTextFile(path_, "game stream", static_cast<std::size_t>(good_bytes) + 1);
  const std::size_t eol = content.find('\n');
  if (eol == std::string::npos) {
    throw std::runtime_error("'" + path_ + "': cannot extend: no complete header line");
  }
  const std::string games =
      content.substr(eol + 1, static_cast<std::size_t>(good_bytes) - (eol + 1));
  WriteFileAtomically(path_, SealRecord(header) + "\n" + games);
  close(fd_);  // the old file's; the new one takes its place
  fd_ = -1;
  fd_ = OpenRegularForAppend(path_);
}

GameStream::~GameStream() {
  if (fd_ >= 0) {
    fsync(fd_);  // best effort here; Sync() is the checked one
    close(fd_);
  }
}

bool GameStream::ReadExisting(nlohmann::ordered_json* game) {
  if (read_ >= existing_) return false;
  if (reader_ != nullptr) last_offset_ = reader_->good_bytes();
  if (reader_ == nullptr || !reader_->Next(game)) {
    throw std::runtime_error(fmt::format("'{}': cannot read back game {}: {}", path_,
                                         read_,
                                         reader_ ? reader_->problem() : "no reader"));
  }
  ++read_;
  return true;
}

std::string GameStream::DropFromLastRead() {
  if (read_ == 0) throw std::logic_error("GameStream::DropFromLastRead before any read");
  const std::string kept = KeepCutOff(last_offset_, read_ + 1);  // game k is line k + 1
  if (ftruncate(fd_, static_cast<off_t>(last_offset_)) != 0) {
    throw std::runtime_error("cannot cut '" + path_ + "': " + std::strerror(errno));
  }
  SyncFile(fd_, path_);
  existing_ = read_ - 1;
  read_ = existing_;
  reader_.reset();
  return kept;
}

void GameStream::Append(const nlohmann::ordered_json& game) {
  WriteAll(fd_, SealRecord(game) + "\n", path_);
}

void GameStream::Sync() { SyncFile(fd_, path_); }

nlohmann::ordered_json GameJson(const Job& job, const MatchResult& r) {
  nlohmann::ordered_json g;
  g["job"] = job.index;
  g["encounter"] = job.encounter;
  g["pair"] = job.pair;
  g["side"] = job.side;
  g["home"] = job.home_spec();
  g["away"] = job.away_spec();
  g["seed"] = job.seed;
  g["score"] = {r.score[0], r.score[1]};
  g["hash"] = fmt::format("{:016x}", r.hash);
  g["stats"] = {{"home", TeamStatsJson(r.stats.team[0])},
                {"away", TeamStatsJson(r.stats.team[1])}};
  // Only when there is one, so the line of every game played to the end is what it
  // always was (committed results keep reproducing byte for byte).
  if (r.forfeit) {
    g["forfeit"] = {{"team", r.forfeit->team == kHome ? "home" : "away"},
                    {"tick", r.forfeit->tick},
                    {"reason", r.forfeit->reason}};
  }
  return g;
}

}  // namespace pitchlab
