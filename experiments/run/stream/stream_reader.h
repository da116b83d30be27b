// Reading a game stream (game_stream.h) record by record, trusting nothing: the header
// is checked first, then each game line's checksum (stream_record.h), every field and
// the job numbers; reading stops at the first record that fails and says where and why.
// Never writes. GameStream resumes from it; `pitchlab verify` checks a run with it.
#pragma once

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace pitchlab {

// The stream format this build writes, and the largest line it reads.
inline constexpr int kStreamVersion = 2;
inline constexpr std::size_t kMaxStreamLineBytes = std::size_t{16} << 20;

class StreamReader {
 public:
  // Opens `path` and reads its header (line 1). Throws std::runtime_error when the file
  // cannot be read, and "FILE:1: ..." when line 1 is complete but not a pitchlab game
  // stream header, has a bad checksum or a version this build does not read (only
  // kStreamVersion: a version-1 stream, which has no checksums, is refused saying it
  // predates them). A file without one complete line (empty, or cut inside the header)
  // has no header: has_header() is false.
  explicit StreamReader(std::string path);

  bool has_header() const { return has_header_; }
  // The header without its "crc" (valid when has_header()).
  const nlohmann::ordered_json& header() const { return header_; }

  // The next game line, checked; false at the end of the file or at the first bad
  // record (then problem() says what was wrong with it).
  bool Next(nlohmann::ordered_json* game);

  std::int64_t games() const { return games_; }            // good game lines read
  std::int64_t good_bytes() const { return good_bytes_; }  // header + good game lines
  // "FILE:LINE: what" about the record reading stopped at; "" when the file ended
  // cleanly. A last line without its '\n' (a write cut short) is such a record.
  const std::string& problem() const { return problem_; }
  std::int64_t problem_line() const { return problem_line_; }  // 1-based; 0: none
  const std::string& path() const { return path_; }

 private:
  enum class LineEnd { kLine, kEnd, kTorn, kTooLong };
  LineEnd ReadLine(std::string* line);
  void ReadHeader();

  std::string path_;
  std::ifstream in_;
  nlohmann::ordered_json header_;
  bool has_header_ = false;
  std::int64_t line_no_ = 0;
  std::int64_t games_ = 0;
  std::int64_t good_bytes_ = 0;
  std::string problem_;
  std::int64_t problem_line_ = 0;
  bool stopped_ = false;
};

}  // namespace pitchlab
