#include "base/text_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace pitchlab {
namespace {

constexpr std::string_view kTempMark = ".tmp-";

std::string Reason(int error) { return std::strerror(error); }

[[noreturn]] void Fail(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error(what + " '" + path + "': " + Reason(error));
}

std::string Parent(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// A new temporary file in `dir` for `name`, created exclusively (O_EXCL, O_NOFOLLOW), so
// a file or link someone put there under that name is never written through.
int CreateTemp(const std::string& dir, const std::string& name, std::string* tmp) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    *tmp = dir + "/." + name + std::string(kTempMark) + std::to_string(getpid()) + "-" +
           std::to_string(counter.fetch_add(1));
    const int fd =
        open(tmp->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST) {
      const int error = errno;
      const std::string failed = *tmp;
      tmp->clear();  // not ours to remove
      Fail("cannot create the temporary file", failed, error);
    }
  }
  tmp->clear();
  throw std::runtime_error("cannot create a temporary file in '" + dir + "'");
}

void SyncFolder(const std::string& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; a folder we cannot open cannot be synced
  const int rc = fsync(fd);
  const int error = errno;
  close(fd);
  // Some file systems cannot sync folders (EINVAL); the data itself is synced.
  if (rc != 0 && error != EINVAL && error != EROFS)
    Fail("cannot sync folder", dir, error);
}

// Writes `data` into an existing device or FIFO (never replaced, never truncated).
void WriteInto(const std::string& path, std::string_view data) {
  const int fd = open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) Fail("cannot write", path, errno);
  try {
    WriteAll(fd, data, path);
  } catch (...) {
    close(fd);
    throw;
  }
  CloseFile(fd, path);
}

// What may be done at `path`: true = write into it (a device or FIFO), false = replace
// it (or create it). Throws for anything that must not be touched.
bool WritesInto(const std::string& path, WriteTarget target) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    Fail("cannot write", path, errno);
  }
  const bool devices = target == WriteTarget::kAlsoDevice;
  if (S_ISLNK(st.st_mode)) {
    struct stat to {};
    if (devices && stat(path.c_str(), &to) == 0 &&
        (S_ISCHR(to.st_mode) || S_ISFIFO(to.st_mode))) {
      return true;
    }
    throw std::runtime_error(
        "cannot write '" + path +
        "': it is a symbolic link, and pitchlab never writes through "
        "one (remove it, or name the file it points to)");
  }
  if (S_ISREG(st.st_mode)) return false;
  if (devices && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) return true;
  throw std::runtime_error("cannot write '" + path + "': it is " +
                           (S_ISDIR(st.st_mode) ? std::string("a folder")
                                                : std::string("not a regular file")) +
                           ", and pitchlab only replaces regular files");
}

}  // namespace

std::string ReadTextFile(const std::string& path, const std::string& what,
                         std::size_t max_bytes) {
  const std::string head = "cannot read " + what;
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) Fail(head, path, errno);
  struct stat st {};
  if (fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    const int error = S_ISDIR(st.st_mode) ? EISDIR : errno;
    close(fd);
    Fail(head, path, error);
  }
  const std::string too_big = head + " '" + path + "': it is larger than the limit of " +
                              std::to_string(max_bytes) + " bytes";
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > max_bytes) {
    close(fd);
    throw std::runtime_error(too_big);
  }
  std::string out;
  char buf[65536];
  while (true) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      close(fd);
      Fail(head, path, error);
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes) {
      close(fd);
      throw std::runtime_error(too_big);
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  return out;
}

void WriteFileAtomically(const std::string& path, std::string_view data,
                         WriteTarget target) {
  if (WritesInto(path, target)) return WriteInto(path, data);
  const std::string dir = Parent(path);
  std::string tmp;
  int fd = -1;
  try {
    fd = CreateTemp(dir, std::filesystem::path(path).filename().string(), &tmp);
    WriteAll(fd, data, tmp);
    SyncFile(fd, tmp);
    const int closing = fd;
    fd = -1;
    CloseFile(closing, tmp);
    if (rename(tmp.c_str(), path.c_str()) != 0) Fail("cannot rename", tmp, errno);
    tmp.clear();
    SyncFolder(dir);
  } catch (const std::runtime_error& e) {
    if (fd >= 0) close(fd);
    if (!tmp.empty()) unlink(tmp.c_str());  // nothing half-written stays behind
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
}

void RemoveStaleTempFiles(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return;
  while (const dirent* e = readdir(d)) {
    const std::string_view name = e->d_name;
    const std::size_t mark = name.rfind(kTempMark);
    if (name.size() < 2 || name[0] != '.' || mark == std::string_view::npos) continue;
    const std::string_view tail = name.substr(mark + kTempMark.size());  // PID-N
    const std::size_t dash = tail.find('-');
    if (dash == std::string_view::npos || dash == 0 || dash + 1 == tail.size() ||
        tail.find_first_not_of("0123456789-") != std::string_view::npos) {
      continue;
    }
    unlinkat(dirfd(d), e->d_name, 0);  // a regular file (never a folder: flags 0)
  }
  closedir(d);
}

int OpenRegularForAppend(const std::string& path) {
  const int fd =
      open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    if (errno == ELOOP) {
      throw std::runtime_error("cannot append to '" + path +
                               "': it is a symbolic link, and pitchlab never writes "
                               "through one");
    }
    Fail("cannot append to", path, errno);
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    throw std::runtime_error("cannot append to '" + path + "': not a regular file");
  }
  return fd;
}

void WriteAll(int fd, std::string_view data, const std::string& path) {
  while (!data.empty()) {
    const ssize_t n = write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail("error while writing", path, n < 0 ? errno : EIO);
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void SyncFile(int fd, const std::string& path) {
  if (fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    Fail("cannot sync", path, errno);
  }
}

void CloseFile(int fd, const std::string& path) {
  if (close(fd) != 0 && errno != EINTR) Fail("error while closing", path, errno);
}

void FlushStandardOutput() {
  errno = 0;
  std::cout.flush();
  const bool stream_ok = static_cast<bool>(std::cout);
  const bool file_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  if (!stream_ok || !file_ok) {
    int error = errno != 0 ? errno : EIO;
    // A write that failed earlier left no errno; a pipe whose reader has gone says so
    // (POLLERR on its write end): "Broken pipe", not "Input/output error".
    pollfd p{STDOUT_FILENO, POLLOUT, 0};
    if (error == EIO && poll(&p, 1, 0) == 1 && (p.revents & POLLERR) != 0) error = EPIPE;
    std::string text = "cannot write to standard output: " + Reason(error);
    if (error == EPIPE) text += " (its reader closed it, e.g. `| head`)";
    throw std::runtime_error(text);
  }
}

}  // namespace pitchlab
