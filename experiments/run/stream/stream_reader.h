// Reading a game stream (game_stream.h) record by record, trusting nothing: the header
// is checked first, then each game line's checksum (stream_record.h), every field and
// the job numbers; reading stops at the first record that fails and says where and why
// (or, read to the end, reports every bad record: `pitchlab verify`). Never writes.
// GameStream resumes from it; `pitchlab verify` checks a run with it.
//
// A gzip-compressed stream (games.jsonl.gz: the form a committed result keeps its games
// in, `pitchlab compress`) is read as the plain one, line for line (zlib).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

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
  // With `to_the_end`, a bad game record does not end the reading: it is listed in
  // problems() and skipped, and the job numbers are followed from the last good line (a
  // line whose job goes back is a duplicate or out of order; a job number that jumps
  // ahead is reported as missing games, its line kept). A torn last line ends it.
  explicit StreamReader(std::string path, bool to_the_end = false);
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  // True when the file is gzip-compressed (read through zlib).
  bool compressed() const { return compressed_; }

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
  // Read to the end: every bad record, "FILE:LINE: what", in file order.
  const std::vector<std::string>& problems() const { return problems_; }
  // The file line the game Next returned last is on (1-based; the header is line 1).
  std::int64_t line() const { return line_no_; }

 private:
  enum class LineEnd { kLine, kEnd, kTorn, kTooLong };
  LineEnd ReadLine(std::string* line);
  int GetByte();
  void SkipRestOfLine();
  void ReadHeader();
  void Problem(const std::string& what);

  std::string path_;
  void* gz_ = nullptr;  // the zlib gzFile (it reads a plain file as it is)
  bool compressed_ = false;
  bool to_the_end_ = false;
  std::vector<char> buffer_;
  std::size_t buffer_at_ = 0, buffer_end_ = 0;
  std::vector<std::string> problems_;
  nlohmann::ordered_json header_;
  bool has_header_ = false;
  std::int64_t line_no_ = 0;
  std::int64_t games_ = 0;
  std::int64_t good_bytes_ = 0;
  std::string problem_;
  std::int64_t problem_line_ = 0;
  std::int64_t next_job_ = 0;        // the job number the next game line should have
  std::int64_t bad_since_good_ = 0;  // bad records read since the last good line
  bool stopped_ = false;
};

}  // namespace pitchlab
