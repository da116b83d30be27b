// isolate=process: the library runs in a pitchlab-team-host process of its own
// (strategies/foreign/team_library.h; the protocol: host_protocol.h).
//
// Why these mechanisms:
//   posix_spawn, never fork(): pitchlab is multi-threaded (TBB), and a forked copy of it
//     could deadlock on a lock some other thread held; posix_spawn execs at once.
//   a memfd block for the call and its handoff (handoff.h): the Environment is written
//     in place, and "call now" / "done" are sequence numbers in the same memory, a
//     spin and then a futex, with no system call while both sides are awake.
//   a SOCK_SEQPACKET socket pair as the liveness channel only: when the child dies its
//     end closes, which a futex could not tell; the parent looks at it between the
//     slices of its futex wait (host_protocol.h).
//   its own process group, killed whole: a library that forks leaves nothing behind.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "strategies/foreign/handoff.h"
#include "strategies/foreign/host_protocol.h"
#include "strategies/foreign/scratch_dir.h"
#include "strategies/foreign/team_library.h"

extern char** environ;

namespace pitchlab::simurosot {
namespace {

constexpr const char* kHostName = "pitchlab-team-host";

// "1 s", "0.25 s"
std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// "SIGSEGV (Segmentation fault)"
std::string SignalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* text = strsignal(sig);
  return (abbrev != nullptr ? std::string("SIG") + abbrev
                            : "signal " + std::to_string(sig)) +
         (text != nullptr ? std::string(" (") + text + ")" : "");
}

// The child's environment: pitchlab's, but under AddressSanitizer (a sanitizer build)
// with the sanitizer's own signal handlers and leak check off, so that a library's
// crash or exit() is reported as the signal or exit code it really is.
std::vector<std::string> ChildEnvironment() {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    if (std::strncmp(*e, "ASAN_OPTIONS=", 13) != 0) env.emplace_back(*e);
  }
#if defined(__SANITIZE_ADDRESS__)
  const char* asan = std::getenv("ASAN_OPTIONS");
  env.push_back(std::string("ASAN_OPTIONS=") + (asan != nullptr ? asan : "") +
                ":handle_segv=0:handle_sigbus=0:handle_abort=0:handle_sigfpe=0:"
                "handle_sigill=0:detect_leaks=0:detect_stack_use_after_return=0");
#else
  if (const char* asan = std::getenv("ASAN_OPTIONS"))
    env.push_back(std::string("ASAN_OPTIONS=") + asan);
#endif
  return env;
}

// The last non-empty line of `path`, at most 200 characters ("" when none).
std::string LastLine(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (last.size() > 200) last = last.substr(0, 200) + "...";
  return last;
}

class ChildLibrary : public TeamLibrary {
 public:
  explicit ChildLibrary(const LibraryOptions& options);
  ~ChildLibrary() override;

  host::Block& block() override { return *block_; }
  // The first call (describe or Create) also waits for the process to start and load
  // the library.
  void Call(host::Command command) override {
    const bool first = command == host::kCreate || command == host::kDescribe;
    Call(command, host::CommandName(command),
         (first ? kCreateAllowance : 1.0) * options_.call_timeout,
         first ? " (with starting its process and loading the library)" : "");
  }
  void Destroy() override {
    try {
      Call(host::kDestroy, "Destroy", options_.call_timeout, "");
    } catch (const TeamFailure&) {
      // after the game: changes nothing (team_library.h)
    }
  }

 private:
  void MapBlock();
  void Spawn();
  void Call(host::Command command, const char* what, double limit_s, const char* note);
  // Collects the dead (or killed) child and returns how it ended.
  std::string Reap(bool kill_first);
  [[noreturn]] void Fail(const std::string& why);

  LibraryOptions options_;
  std::filesystem::path work_dir_;
  int block_fd_ = -1;
  host::Shared* shared_ = nullptr;
  host::Block* block_ = nullptr;  // &shared_->block
  int socket_ = -1;               // our end
  int child_socket_ = -1;
  pid_t pid_ = -1;
  std::uint32_t calls_ = 0;  // the last call's sequence number
  host::Spinner spinner_;    // for the answers
};

ChildLibrary::ChildLibrary(const LibraryOptions& options) : options_(options) {
  work_dir_ = MakeScratchDir("team");
  try {
    MapBlock();
    Spawn();
  } catch (...) {
    if (shared_ != nullptr) munmap(shared_, sizeof(host::Shared));
    for (int fd : {block_fd_, socket_, child_socket_}) {
      if (fd >= 0) close(fd);
    }
    RemoveScratchDir(work_dir_);
    throw;
  }
}

void ChildLibrary::MapBlock() {
  const int fd = memfd_create("pitchlab-team", MFD_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error(std::string("memfd_create: ") + std::strerror(errno));
  // Above the descriptors the child is given (3 and 4), so that posix_spawn's dup2
  // always makes a fresh descriptor without FD_CLOEXEC.
  block_fd_ = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  if (block_fd_ < 0 || ftruncate(block_fd_, sizeof(host::Shared)) != 0) {
    throw std::runtime_error(std::string("shared memory for a team: ") +
                             std::strerror(errno));
  }
  void* p = mmap(nullptr, sizeof(host::Shared), PROT_READ | PROT_WRITE, MAP_SHARED,
                 block_fd_, 0);
  if (p == MAP_FAILED)
    throw std::runtime_error(std::string("mmap: ") + std::strerror(errno));
  shared_ = new (p) host::Shared{};
  block_ = &shared_->block;
  block_->magic = host::kMagic;
}

void ChildLibrary::Spawn() {
  int pair[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) {
    throw std::runtime_error(std::string("socketpair: ") + std::strerror(errno));
  }
  socket_ = fcntl(pair[0], F_DUPFD_CLOEXEC, 10);
  child_socket_ = fcntl(pair[1], F_DUPFD_CLOEXEC, 10);
  close(pair[0]);
  close(pair[1]);
  if (socket_ < 0 || child_socket_ < 0)
    throw std::runtime_error("socketpair: no descriptors");

  const std::string host_path = TeamHostPath();
  const std::string stderr_path = (work_dir_ / "stderr.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, block_fd_, host::kBlockFd);
  posix_spawn_file_actions_adddup2(&actions, child_socket_, host::kSocketFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(
      &attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);

  const std::string memory = std::to_string(options_.memory_limit_mb);
  const std::string parent = std::to_string(getpid());
  std::vector<std::string> args{host_path, options_.path, work_dir_.string(), memory,
                                parent};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = ChildEnvironment();
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  const int rc =
      posix_spawn(&pid_, host_path.c_str(), &actions, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(child_socket_);  // the child's copy is the one left: its death closes it
  child_socket_ = -1;
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start '" + host_path + "': " + std::strerror(rc));
  }
}

ChildLibrary::~ChildLibrary() {
  if (pid_ > 0) {
    // kQuit (and closing our end) tells the host to return; one that does not (a
    // library that hangs in a destructor) is killed after a short grace.
    shared_->handoff.command = host::kQuit;
    host::Publish(shared_->handoff.call, shared_->handoff.host_sleeping, ++calls_);
    shutdown(socket_, SHUT_RDWR);
    Reap(false);
  }
  if (socket_ >= 0) close(socket_);
  if (shared_ != nullptr) munmap(shared_, sizeof(host::Shared));
  if (block_fd_ >= 0) close(block_fd_);
  RemoveScratchDir(work_dir_);
}

void ChildLibrary::Call(host::Command command, const char* what, double limit_s,
                        const char* note) {
  if (pid_ <= 0)
    throw TeamFailure(std::string(what) + ": the library's process has ended");
  host::Handoff& h = shared_->handoff;
  h.command = command;
  const std::uint32_t n = ++calls_;
  host::Publish(h.call, h.host_sleeping, n);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
  switch (host::WaitFor(h.answer, h.parent_sleeping, n, deadline, host::kParentSlice,
                        socket_, spinner_)) {
    case host::WaitResult::kTimedOut:
      Reap(true);
      Fail(std::string(what) + ": no answer within " + Seconds(limit_s) + note +
           " (time limit call_timeout; the library was stopped)");
    case host::WaitResult::kHungUp:
      Fail(std::string(what) + ": " + Reap(false));
    case host::WaitResult::kReady:
      break;
  }
  const unsigned char status = h.status;
  if (status == host::kOk) return;
  block_->message[host::kMessageSize - 1] = '\0';
  const std::string message = block_->message;
  Reap(true);
  if (status == host::kLoadFailed || status == host::kThrew) Fail(message);
  Fail(std::string(what) +
       ": the library's process answered nonsense (its memory is "
       "corrupt)");
}

std::string ChildLibrary::Reap(bool kill_first) {
  if (pid_ <= 0) return "the library's process has ended";
  // The group is killed while its leader is at most a zombie (not yet collected), so
  // its id cannot belong to anyone else yet.
  if (kill_first) kill(-pid_, SIGKILL);
  // A process whose socket closed is exiting; give it a moment, then make sure.
  bool ended = false;
  for (int i = 0; i < 2000 && !ended; ++i) {
    siginfo_t info{};
    ended =
        waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid_;
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(-pid_, SIGKILL);  // what is left of the group (all of it, if it would not end)
  int st = 0;
  pid_t got;
  do {
    got = waitpid(pid_, &st, 0);
  } while (got < 0 && errno == EINTR);
  pid_ = -1;
  std::string why;
  if (got < 0) {
    why = "the library's process vanished";
  } else if (WIFSIGNALED(st)) {
    why = "killed by signal " + SignalName(WTERMSIG(st));
  } else if (WIFEXITED(st)) {
    why = "the library ended its process (exit code " + std::to_string(WEXITSTATUS(st)) +
          ")";
  } else {
    why = "the library's process ended";
  }
  const std::string last = LastLine(work_dir_ / "stderr.txt");
  if (!last.empty()) why += "; its last line on stderr: " + last;
  return why;
}

void ChildLibrary::Fail(const std::string& why) { throw TeamFailure(why); }

std::string Executable(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0
             ? p.string()
             : "";
}

}  // namespace

std::string TeamHostPath() {
  static const std::string found = [] {
    if (const char* env = std::getenv("PITCHLAB_TEAM_HOST");
        env != nullptr && *env != '\0') {
      return Executable(env).empty() ? std::string() : std::string(env);
    }
    std::error_code ec;
    const std::filesystem::path self =
        std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return std::string();
    for (const std::filesystem::path& dir :
         {self.parent_path(), self.parent_path().parent_path()}) {
      const std::string p = Executable(dir / kHostName);
      if (!p.empty()) return p;
    }
    return std::string();
  }();
  if (found.empty()) {
    throw std::runtime_error(
        std::string("cannot find ") + kHostName +
        ", the helper that runs SimuroSot libraries in a process of their own (looked at "
        "$PITCHLAB_TEAM_HOST, then beside this program and in its parent folder); it is "
        "built and installed beside pitchlab. Set PITCHLAB_TEAM_HOST to its path, or "
        "play "
        "the library in-process with isolate=none");
  }
  return found;
}

std::unique_ptr<TeamLibrary> StartInChild(const LibraryOptions& options) {
  return std::make_unique<ChildLibrary>(options);
}

}  // namespace pitchlab::simurosot
