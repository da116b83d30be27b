#include "experiments/report/external_tool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace pitchlab {

std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    if (!dir.empty()) {
      const std::string candidate = dir + "/" + name;
      struct stat st {};
      if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
          access(candidate.c_str(), X_OK) == 0) {
        return candidate;
      }
    }
    start = end + 1;
  }
  return "";
}

std::string RunTool(const std::vector<std::string>& args,
                    const std::string& stderr_file) {
  return RunTool(args, stderr_file, nullptr);
}

std::string RunTool(const std::vector<std::string>& args, const std::string& stderr_file,
                    std::string* output) {
  if (args.empty()) return "no tool to run";
  const std::string tool = args[0];
  const std::string name = std::filesystem::path(tool).filename().string();
  std::vector<std::string> owned = args;
  std::vector<char*> argv;
  for (std::string& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out_pipe[2] = {-1, -1};
  if (output != nullptr && pipe2(out_pipe, O_CLOEXEC) != 0) {
    return "cannot start '" + tool + "': pipe: " + std::strerror(errno);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (output != nullptr) {
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  if (stderr_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0600);
  }
  // The tool gets every signal's default action, SIGPIPE's too (pitchlab ignores it).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  sigset_t all;
  sigfillset(&all);
  posix_spawnattr_setsigdefault(&attr, &all);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, tool.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (output != nullptr) close(out_pipe[1]);
  if (rc != 0) {
    if (output != nullptr) close(out_pipe[0]);
    return "cannot start '" + tool + "': " + std::strerror(rc);
  }
  std::string read_error;
  if (output != nullptr) {
    output->clear();
    char buf[65536];
    for (;;) {
      const ssize_t n = read(out_pipe[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        read_error = std::string("cannot read its output: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;
      if (output->size() + static_cast<std::size_t>(n) > kMaxToolOutputBytes) {
        read_error = "its output is larger than " +
                     std::to_string(kMaxToolOutputBytes >> 20) + " MiB";
        break;
      }
      output->append(buf, static_cast<std::size_t>(n));
    }
    close(out_pipe[0]);  // a tool still writing gets EPIPE, then exits
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "cannot wait for '" + tool + "': " + std::strerror(errno);
  }
  if (!read_error.empty()) return name + ": " + read_error;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) {
    return name + " was killed by signal " + std::to_string(WTERMSIG(status));
  }
  return name + " exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace pitchlab
