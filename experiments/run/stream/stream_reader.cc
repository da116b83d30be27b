#include "experiments/run/stream/stream_reader.h"

#include <fmt/format.h>
#include <zlib.h>

#include <stdexcept>

#include "experiments/run/stream/stream_record.h"

namespace pitchlab {
namespace {

bool IsStreamHeader(const nlohmann::ordered_json& j) {
  return j.is_object() && j.contains("type") && j.at("type") == "pitchlab_games";
}

constexpr std::size_t kReadBuffer = std::size_t{1} << 16;

}  // namespace

StreamReader::StreamReader(std::string path, bool to_the_end)
    : path_(std::move(path)), to_the_end_(to_the_end), buffer_(kReadBuffer) {
  // zlib reads a file that is not gzip-compressed as it is ("transparent" reading).
  gzFile gz = gzopen(path_.c_str(), "rb");
  if (gz == nullptr) throw std::runtime_error("cannot read '" + path_ + "'");
  gz_ = gz;
  gzbuffer(gz, static_cast<unsigned>(kReadBuffer));
  try {
    // gzdirect is valid once the first bytes have been looked at.
    const int c = GetByte();
    compressed_ = gzdirect(gz) == 0;
    if (c != -1) --buffer_at_;
    ReadHeader();
  } catch (...) {
    gzclose(gz);
    gz_ = nullptr;
    throw;
  }
}

StreamReader::~StreamReader() {
  if (gz_ != nullptr) gzclose(static_cast<gzFile>(gz_));
}

int StreamReader::GetByte() {
  if (buffer_at_ == buffer_end_) {
    const int n = gzread(static_cast<gzFile>(gz_), buffer_.data(),
                         static_cast<unsigned>(buffer_.size()));
    if (n < 0) {
      int code = 0;
      const char* what = gzerror(static_cast<gzFile>(gz_), &code);
      throw std::runtime_error(fmt::format("cannot read '{}': {}", path_,
                                           what != nullptr ? what : "read error"));
    }
    buffer_at_ = 0;
    buffer_end_ = static_cast<std::size_t>(n);
    if (n == 0) {
      // The end: of the file, or of a compressed one that was cut short.
      int code = 0;
      const char* what = gzerror(static_cast<gzFile>(gz_), &code);
      if (code != Z_OK && code != Z_BUF_ERROR) {
        throw std::runtime_error(fmt::format("cannot read '{}': {}", path_,
                                             what != nullptr ? what : "read error"));
      }
      if (compressed_ && code == Z_BUF_ERROR) {
        throw std::runtime_error(fmt::format(
            "cannot read '{}': the compressed file is cut short (unexpected end)",
            path_));
      }
      return -1;
    }
  }
  return static_cast<unsigned char>(buffer_[buffer_at_++]);
}

StreamReader::LineEnd StreamReader::ReadLine(std::string* line) {
  line->clear();
  while (true) {
    const int c = GetByte();
    if (c == -1) return line->empty() ? LineEnd::kEnd : LineEnd::kTorn;
    if (c == '\n') return LineEnd::kLine;
    if (line->size() >= kMaxStreamLineBytes) return LineEnd::kTooLong;
    line->push_back(static_cast<char>(c));
  }
}

void StreamReader::SkipRestOfLine() {
  for (int c = GetByte(); c != -1 && c != '\n'; c = GetByte()) {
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

void StreamReader::Problem(const std::string& what) {
  const std::string p = fmt::format("{}:{}: {}", path_, line_no_, what);
  if (problem_.empty()) {
    problem_ = p;
    problem_line_ = line_no_;
  }
  problems_.push_back(p);
}

bool StreamReader::Next(nlohmann::ordered_json* game) {
  if (!has_header_ || stopped_) return false;
  while (true) {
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
      if (to_the_end_) SkipRestOfLine();
    } else {
      what = OpenRecord(line, &j);
      if (what.empty() && to_the_end_ && j.is_object() && j.contains("job") &&
          j.at("job").is_number_integer() && j.at("job").get<std::int64_t>() >= 0) {
        // Every field checked against the line's own job number; the order after.
        const std::int64_t job = j.at("job").get<std::int64_t>();
        what = GameLineError(j, job);
        if (what.empty() && job < next_job_) {
          what = fmt::format(
              "field 'job' is {}, but the lines before reached job {} already: a "
              "duplicated or misplaced line",
              job, next_job_ - 1);
        } else if (what.empty() && job > next_job_ + bad_since_good_) {
          // Missing beyond what the bad lines since the last good one may have held.
          const std::int64_t from = next_job_ + bad_since_good_;
          Problem(fmt::format(
              "field 'job' is {}, expected {}: {} (the line is kept)", job, from,
              job - 1 == from
                  ? fmt::format("game {} is missing", from)
                  : fmt::format("games {} to {} are missing", from, job - 1)));
        }
      } else if (what.empty()) {
        what = GameLineError(j, next_job_);
      }
    }
    if (!what.empty()) {
      Problem(what);
      // A record that could not be read may have held the next game (a duplicate's job
      // is known: it held none).
      const bool earlier_job = j.is_object() && j.contains("job") &&
                               j.at("job").is_number_integer() &&
                               j.at("job").get<std::int64_t>() < next_job_;
      if (!earlier_job) ++bad_since_good_;
      if (!to_the_end_ || end == LineEnd::kTorn) {
        stopped_ = true;
        return false;
      }
      continue;
    }
    next_job_ = j.at("job").get<std::int64_t>() + 1;
    bad_since_good_ = 0;
    ++games_;
    good_bytes_ += static_cast<std::int64_t>(line.size()) + 1;
    *game = std::move(j);
    return true;
  }
}

}  // namespace pitchlab
