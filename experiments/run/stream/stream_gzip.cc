#include "experiments/run/stream/stream_gzip.h"

#include <fmt/format.h>
#include <zlib.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "base/text_file.h"
#include "experiments/run/stream/stream_reader.h"

namespace pitchlab {

std::string FolderStreamPath(const std::string& dir) {
  const std::string plain = dir + "/" + kStreamFile;
  const std::string gz = dir + "/" + kCompressedStreamFile;
  std::error_code ec;
  if (!std::filesystem::exists(plain, ec) && std::filesystem::exists(gz, ec)) return gz;
  return plain;
}

std::string GzipBytes(std::string_view data) {
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper, whose header zlib writes with no name and time 0.
  if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("gzip: cannot start zlib's deflate");
  }
  std::string out;
  out.resize(deflateBound(&z, static_cast<uLong>(data.size())));
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  const std::size_t size = z.total_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("gzip: zlib's deflate failed");
  out.resize(size);
  return out;
}

std::string GunzipFile(const std::string& path) {
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) throw std::runtime_error("cannot read '" + path + "'");
  std::string out;
  char buf[1 << 16];
  while (true) {
    const int n = gzread(gz, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    int code = 0;
    const char* what = gzerror(gz, &code);
    const std::string why = what != nullptr ? what : "read error";
    gzclose(gz);
    if (n < 0 || (code != Z_OK)) {
      throw std::runtime_error(fmt::format("cannot read '{}': {}", path,
                                           code == Z_BUF_ERROR ? "cut short" : why));
    }
    return out;
  }
}

CompressedStream CompressFolderStream(const std::string& dir) {
  const std::string plain = dir + "/" + kStreamFile;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(plain, ec)) {
    throw std::runtime_error("'" + dir + "' has no " + kStreamFile + " to compress");
  }
  StreamReader reader(plain, /*to_the_end=*/true);
  if (reader.compressed()) {
    throw std::runtime_error("'" + plain + "' is compressed already");
  }
  if (!reader.has_header()) {
    throw std::runtime_error("'" + plain + "' has no complete header line");
  }
  nlohmann::ordered_json game;
  while (reader.Next(&game)) {
  }
  if (!reader.problems().empty()) {
    throw std::runtime_error(fmt::format(
        "{} ({} bad line(s)); a damaged stream is not compressed (`pitchlab verify {}` "
        "lists them)",
        reader.problems().front(), reader.problems().size(), dir));
  }
  const std::string data =
      ReadTextFile(plain, "game stream", std::numeric_limits<std::size_t>::max());
  CompressedStream out;
  out.path = dir + "/" + kCompressedStreamFile;
  out.games = reader.games();
  out.bytes = static_cast<std::int64_t>(data.size());
  const std::string gz = GzipBytes(data);
  out.compressed_bytes = static_cast<std::int64_t>(gz.size());
  WriteFileAtomically(out.path, gz);
  return out;
}

}  // namespace pitchlab
