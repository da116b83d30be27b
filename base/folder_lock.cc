#include "base/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace pitchlab {
namespace {

std::string Reason(int error) { return std::strerror(error); }

// The command line of this process from /proc (arguments joined by spaces).
std::string CommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text) {
    if (c == '\0' || c == '\n') c = ' ';
  }
  if (text.size() > 1000) text = text.substr(0, 1000) + "...";
  return text.empty() ? "?" : text;
}

// What the lock file `fd` holds (the holder's description), trimmed.
std::string ReadHolder(int fd) {
  char buf[2048];
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "a process that has not said who it is yet" : text;
}

// This process's start, as UTC "2024-05-01T12:00:00Z" (the wall clock: the lock file
// tells people who holds a folder; it is no outcome of any run).
std::string StartTime() {
  static const std::time_t start = std::time(nullptr);  // the first lock taken
  std::tm utc{};
  gmtime_r(&start, &utc);
  char text[32] = {};
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

std::string ProcessDescription() {
  char host[HOST_NAME_MAX + 1] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "?");
  std::ostringstream out;
  out << "pid " << getpid() << " host " << host << " started " << StartTime()
      << " command " << CommandLine();
  return out.str();
}

struct FolderLock::Held {
  std::string path;
  int fd = -1;
  ~Held() {
    // Unlinked while still locked, so a process that opened the old file before it
    // was unlinked finds, once it gets the lock, that it locked a file no longer there
    // and tries again (see Acquire); nobody ever holds a lock on a vanished file.
    unlink(path.c_str());
    close(fd);
  }
};

namespace {

std::mutex& HeldMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::weak_ptr<FolderLock::Held>>& HeldLocks() {
  static std::map<std::string, std::weak_ptr<FolderLock::Held>> held;
  return held;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) {
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(dir, ec).string();
  const std::string path = (ec ? dir : key) + "/" + kFileName;
  std::lock_guard<std::mutex> guard(HeldMutex());
  if (auto it = HeldLocks().find(path); it != HeldLocks().end()) {
    if ((held_ = it->second.lock())) return;  // this process holds it already
  }
  for (int attempt = 0;; ++attempt) {
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw std::runtime_error("cannot lock output folder '" + dir + "': cannot open '" +
                               path + "': " + Reason(errno));
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = ReadHolder(fd);
      close(fd);
      if (error == EWOULDBLOCK) {
        throw std::runtime_error(
            "output folder '" + dir + "' is in use by another run (" + holder +
            "); wait for it to finish, or use another output folder");
      }
      throw std::runtime_error("cannot lock '" + path + "': " + Reason(error));
    }
    // Locked; but is it still the file at `path` (not one a finishing holder unlinked)?
    struct stat by_fd {
    }, by_path{};
    if (fstat(fd, &by_fd) == 0 && stat(path.c_str(), &by_path) == 0 &&
        by_fd.st_dev == by_path.st_dev && by_fd.st_ino == by_path.st_ino) {
      const std::string text = ProcessDescription() + "\n";
      if (ftruncate(fd, 0) != 0 || pwrite(fd, text.data(), text.size(), 0) < 0) {
        // The lock holds all the same; only the description for others is missing.
      }
      held_ = std::make_shared<Held>();
      held_->path = path;
      held_->fd = fd;
      HeldLocks()[path] = held_;
      return;
    }
    close(fd);
    if (attempt > 100)
      throw std::runtime_error("cannot lock '" + path + "': it keeps changing");
  }
}

FolderLock::~FolderLock() {
  std::lock_guard<std::mutex> guard(HeldMutex());
  held_.reset();  // the last reference unlinks and closes
}

}  // namespace pitchlab
