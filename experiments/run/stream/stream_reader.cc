#include "experiments/run/stream/stream_reader.h"

#include <fmt/format.h>

#include <stdexcept>

#include "experiments/run/stream/stream_record.h"

namespace pitchlab {
namespace {

bool IsStreamHeader(const nlohmann::ordered_json& j) {
  return j.is_object() && j.contains("type") && j.at("type") == "pitchlab_games";
}

}  // namespace

StreamReader::StreamReader(std::string path) : path_(std::move(path)) {
  in_.open(path_, std::ios::binary);
  if (!in_) throw std::runtime_error("cannot read '" + path_ + "'");
  ReadHeader();
}

StreamReader::LineEnd StreamReader::ReadLine(std::string* line) {
  line->clear();
  std::streambuf* buf = in_.rdbuf();
  while (true) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      return line->empty() ? LineEnd::kEnd : LineEnd::kTorn;
    }
    if (c == '\n') return LineEnd::kLine;
    if (line->size() >= kMaxStreamLineBytes) return LineEnd::kTooLong;
    line->push_back(static_cast<char>(c));
  }
}

void StreamReader::ReadHeader() {
  std::string line;
  const LineEnd end = ReadLine(&line);
  line_no_ = 1;
  if (end == LineEnd::kEnd || end == LineEnd::kTorn) return;  // no header (yet)
  const std::string at = path_ + ":1: ";
  if (end == LineEnd::kTooLong) {
    throw std::runtime_error(at + "not a pitchlab game stream (line 1 is longer than " +
                             std::to_string(kMaxStreamLineBytes) + " bytes)");
  }
  nlohmann::ordered_json j;
  if (const std::string sealed = OpenRecord(line, &j); !sealed.empty()) {
    if (!ParseUnsealed(line, &j).empty() || !IsStreamHeader(j)) {
      throw std::runtime_error(at + "not a pitchlab game stream header");
    }
    if (j.contains("version") && j.at("version") == 1 && !j.contains("crc")) {
      throw std::runtime_error(fmt::format(
          "{}a version-1 game stream: it predates checksums (its lines carry no 'crc'), "
          "so damage to it cannot be told from data; this build reads version {} only. "
          "Regenerate it: move it away (or delete it) and run the same command or config "
          "again",
          at, kStreamVersion));
    }
    throw std::runtime_error(at + "game stream header: " + sealed);
  }
  if (!IsStreamHeader(j) || !j.contains("run") || !j.contains("version")) {
    throw std::runtime_error(at + "not a pitchlab game stream header");
  }
  if (j.at("version") != kStreamVersion) {
    throw std::runtime_error(
        fmt::format("{}game stream version {}; this build reads "
                    "version {} only",
                    at, j.at("version").dump(), kStreamVersion));
  }
  header_ = std::move(j);
  has_header_ = true;
  good_bytes_ = static_cast<std::int64_t>(line.size()) + 1;
}

bool StreamReader::Next(nlohmann::ordered_json* game) {
  if (!has_header_ || stopped_) return false;
  std::string line;
  const LineEnd end = ReadLine(&line);
  ++line_no_;
  std::string what;
  nlohmann::ordered_json j;
  if (end == LineEnd::kEnd) {
    stopped_ = true;
    return false;
  } else if (end == LineEnd::kTorn) {
    what = "torn last line (no '\\n' at its end: a write was cut short)";
  } else if (end == LineEnd::kTooLong) {
    what = fmt::format("line longer than {} bytes", kMaxStreamLineBytes);
  } else {
    what = OpenRecord(line, &j);
    if (what.empty()) what = GameLineError(j, games_);
  }
  if (!what.empty()) {
    problem_ = fmt::format("{}:{}: {}", path_, line_no_, what);
    problem_line_ = line_no_;
    stopped_ = true;
    return false;
  }
  ++games_;
  good_bytes_ += static_cast<std::int64_t>(line.size()) + 1;
  *game = std::move(j);
  return true;
}

}  // namespace pitchlab
