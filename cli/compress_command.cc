// `pitchlab compress DIR`: writes DIR/games.jsonl.gz from DIR/games.jsonl, every line
// checked first (experiments/run/stream/stream_gzip.h). The compressed bytes are a pure
// function of the stream's (zlib level 9, no name or time in the header), so a result
// regenerated anywhere compresses to the same file: the form a committed result keeps its
// games in when games.jsonl is too large to commit. `pitchlab verify`, a resumed run and
// Python's read_games read it.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "experiments/run/stream/stream_gzip.h"

namespace pitchlab {
namespace {

CommandRunner AddCompressCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "compress",
      "Write a run folder's games.jsonl.gz from its games.jsonl (every line checked "
      "first; the same bytes for the same games): how a committed result keeps a stream "
      "too large to commit. verify, a resumed run and read_games read it");
  cmd->add_option("dir", *dir, "The run's output folder")->required();
  return [dir] {
    const CompressedStream c = CompressFolderStream(*dir);
    std::cout << fmt::format("{}: {} games, {} bytes compressed to {}\n", c.path, c.games,
                             c.bytes, c.compressed_bytes);
    return 0;
  };
}

PITCHLAB_REGISTER_COMMAND("compress", 35, AddCompressCommand);

}  // namespace
}  // namespace pitchlab
