// Debian's command-line tools that pitchlab drives but never reimplements (rsvg-convert
// for PNGs of plots and clip frames, ffmpeg for clips): finding one on PATH, and running
// it with its output kept away from pitchlab's own progress lines.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pitchlab {

// The first regular, executable file NAME in the folders of PATH ("" when there is none,
// or PATH is unset).
std::string FindOnPath(const std::string& name);

// Runs args[0] (a path, as FindOnPath gives) with args[1..], no standard input, standard
// output dropped and standard error written to `stderr_file` ("" drops it too). Returns
// "" when it exited with status 0, else what went wrong: "cannot start 'TOOL': REASON"
// or "TOOL exited with status N" / "TOOL was killed by signal N" (TOOL: the file name).
std::string RunTool(const std::vector<std::string>& args,
                    const std::string& stderr_file = "");

// The same, with the tool's standard output read into *output (at most
// kMaxToolOutputBytes; more is an error) instead of dropped.
inline constexpr std::size_t kMaxToolOutputBytes = std::size_t{256} << 20;
std::string RunTool(const std::vector<std::string>& args, const std::string& stderr_file,
                    std::string* output);

}  // namespace pitchlab
