#include "experiments/play/game_stream.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiments/metrics/team_stats_json.h"
#include "strategies/spec.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json Header(const nlohmann::ordered_json& run) {
  return {{"type", "pitchlab_games"}, {"version", 1}, {"run", run}};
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

GameStream::GameStream(std::string path, const nlohmann::ordered_json& run)
    : path_(std::move(path)) {
  const nlohmann::ordered_json header = Header(run);
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    ScanExisting(header);
    file_ = std::fopen(path_.c_str(), "ab");
    reader_ = std::make_unique<std::ifstream>(path_, std::ios::binary);
    reader_->seekg(header_bytes_);
  } else {
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_ != nullptr) {
      const std::string line = header.dump() + "\n";
      std::fwrite(line.data(), 1, line.size(), file_);
      std::fflush(file_);
    }
  }
  if (file_ == nullptr) throw std::runtime_error("cannot open '" + path_ + "' for writing");
}

// Checks the header and counts the complete game lines; cuts a torn end off the file.
void GameStream::ScanExisting(const nlohmann::ordered_json& header) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path_ + "'");
  std::string line;
  std::int64_t good_bytes = 0;
  std::int64_t line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof()) break;  // a last line without '\n' is torn
    nlohmann::ordered_json j;
    try {
      j = nlohmann::ordered_json::parse(line);
    } catch (const nlohmann::json::exception&) {
      if (!header_seen) {
        throw std::runtime_error(fmt::format("'{}' line 1: not a pitchlab game stream header; "
                                             "refusing to touch it (use another output folder)",
                                             path_));
      }
      break;  // a torn line: everything from here on is played again
    }
    if (!header_seen) {
      const Difference diff = FirstDiff(j, header, "");
      if (!diff.path.empty()) {
        const bool specs = diff.a != nullptr && diff.b != nullptr &&
                           diff.a->is_string() && diff.b->is_string();
        throw std::runtime_error(fmt::format(
            "'{}' holds games of a different run ('{}' differs from this run's{}); "
            "refusing "
            "to mix them. Use another --out folder, or delete the file to start over",
            path_, diff.path,
            specs ? SpecDifference(diff.a->get<std::string>(), diff.b->get<std::string>())
                  : ""));
      }
      header_seen = true;
      header_bytes_ = static_cast<std::int64_t>(line.size()) + 1;
    } else if (!j.contains("job") || !j["job"].is_number_integer() ||
               j["job"].get<std::int64_t>() != existing_) {
      throw std::runtime_error(fmt::format("'{}' line {}: expected game {} here; the file "
                                           "is damaged (delete it to start over)",
                                           path_, line_no, existing_));
    } else {
      ++existing_;
    }
    good_bytes += static_cast<std::int64_t>(line.size()) + 1;
  }
  if (!header_seen) {
    throw std::runtime_error("'" + path_ + "' is empty or torn before its header; delete it");
  }
  in.close();
  std::error_code ec;
  std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(good_bytes), ec);
  if (ec) throw std::runtime_error("cannot cut the torn end of '" + path_ + "': " + ec.message());
}

GameStream::~GameStream() {
  if (file_ != nullptr) std::fclose(file_);
}

bool GameStream::ReadExisting(nlohmann::ordered_json* game) {
  if (read_ >= existing_) return false;
  std::string line;
  if (!std::getline(*reader_, line)) {
    throw std::runtime_error(fmt::format("'{}': cannot read back game {}", path_, read_));
  }
  *game = nlohmann::ordered_json::parse(line);
  ++read_;
  return true;
}

void GameStream::Append(const nlohmann::ordered_json& game) {
  const std::string line = game.dump() + "\n";
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
    throw std::runtime_error("error while writing '" + path_ + "' (disk full?)");
  }
}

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
  g["stats"] = {{"home", TeamStatsJson(r.stats.team[0])}, {"away", TeamStatsJson(r.stats.team[1])}};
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
