// Runs the built `pitchlab` binary for end-to-end tests and captures what it prints.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pitchlab::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout, and stderr too when asked
};

// `args` is appended to the binary's path as shell words (quote them yourself); the
// command runs in `cwd` ("" = the test's current directory; no quotes in it).
inline CliResult RunPitchlab(const std::string& args, bool merge_stderr = false,
                             const std::string& cwd = "") {
  const std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") +
                          std::string(PITCHLAB_BINARY_DIR) + "/pitchlab " + args +
                          (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace pitchlab::testing
