// A run folder's game stream kept compressed: games.jsonl.gz, the gzip form of
// games.jsonl in which a committed result keeps its games (`pitchlab compress DIR`
// writes it; every reader of a folder's stream reads it: StreamReader, so `pitchlab
// verify`, a resumed run and Python's read_games). The compressed bytes are a pure
// function of the stream's: zlib level 9, no file name and time 0 in the gzip header.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace pitchlab {

inline constexpr const char* kStreamFile = "games.jsonl";
inline constexpr const char* kCompressedStreamFile = "games.jsonl.gz";

// The stream of run folder `dir`: DIR/games.jsonl when it exists, else DIR/games.jsonl.gz
// when that exists, else DIR/games.jsonl (which does not).
std::string FolderStreamPath(const std::string& dir);

// `data` gzip-compressed, deterministically (level 9, no name, time 0).
std::string GzipBytes(std::string_view data);
// The content of the gzip file `path`. Throws std::runtime_error naming it when it
// cannot be read or is damaged or cut short.
std::string GunzipFile(const std::string& path);

struct CompressedStream {
  std::string path;  // the games.jsonl.gz written
  std::int64_t games = 0;
  std::int64_t bytes = 0, compressed_bytes = 0;
};
// Writes DIR/games.jsonl.gz (atomically) from DIR/games.jsonl after checking every line
// of it (StreamReader, to the end). Throws std::runtime_error when there is no stream or
// it has a bad line (nothing is written then).
CompressedStream CompressFolderStream(const std::string& dir);

}  // namespace pitchlab
