// Safe files (base/text_file.h, crc32.h, folder_lock.h): bounded reads, atomic
// writes that replace only regular files and leave no temporary file behind, checked
// standard output, the CRC-32, and the output-folder lock across processes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "base/crc32.h"
#include "base/folder_lock.h"
#include "base/text_file.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

class SafeFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("safe_files"); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // The names in the folder (temporary files included).
  std::vector<std::string> Names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

// Runs `body` in a child process; its exit code (or -signal when it was killed).
template <typename F>
int InChild(F body) {
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("6789", Crc32("12345")), Crc32("123456789"));
  EXPECT_EQ(Crc32Hex(0xCBF43926u), "cbf43926");
  EXPECT_EQ(Crc32Hex(1), "00000001");
}

TEST_F(SafeFiles, ReadsAreBoundedAndNameTheFile) {
  WriteFileAtomically(Path("a.txt"), "hello");
  EXPECT_EQ(ReadTextFile(Path("a.txt"), "note"), "hello");
  try {
    ReadTextFile(Path("a.txt"), "note", 4);
    FAIL() << "a file above the limit was read";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "a.txt") && Contains(e.what(), "limit of 4 bytes"))
        << e.what();
  }
  // An endless device stops at the bound at once instead of filling the memory.
  EXPECT_THROW(ReadTextFile("/dev/zero", "config", 1 << 20), std::runtime_error);
  try {
    ReadTextFile(dir_.string(), "params file");
    FAIL() << "a folder was read as a file";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "params file") && Contains(e.what(), "directory"))
        << e.what();
  }
  EXPECT_THROW(ReadTextFile(Path("missing"), "note"), std::runtime_error);
}

TEST_F(SafeFiles, ReplacesRegularFilesOnlyAndNeverWritesThroughALink) {
  const std::string file = Path("out.txt");
  WriteFileAtomically(file, "one");
  WriteFileAtomically(file, "two");
  EXPECT_EQ(ReadTextFile(file, "out"), "two");
  // A link to a file outside the folder: refused, and the file it names is untouched.
  const std::string outside = Path("outside.txt");
  WriteFileAtomically(outside, "keep");
  fs::create_symlink(outside, Path("link.txt"));
  try {
    WriteFileAtomically(Path("link.txt"), "evil");
    FAIL() << "wrote through a symbolic link";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "symbolic link")) << e.what();
  }
  EXPECT_EQ(ReadTextFile(outside, "out"), "keep");
  EXPECT_TRUE(fs::is_symlink(Path("link.txt")));
  // A folder is not replaced.
  fs::create_directory(Path("sub"));
  EXPECT_THROW(WriteFileAtomically(Path("sub"), "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(Path("sub")));
  // A device is refused as a run's file, written into (never replaced) when asked for.
  EXPECT_THROW(WriteFileAtomically("/dev/null", "x"), std::runtime_error);
  WriteFileAtomically("/dev/null", "x", WriteTarget::kAlsoDevice);
  struct stat st {};
  ASSERT_EQ(lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  // No temporary file is left behind by any of this.
  EXPECT_EQ(Names(),
            (std::vector<std::string>{"link.txt", "out.txt", "outside.txt", "sub"}));
}

TEST_F(SafeFiles, AFailedWriteLeavesTheOldFileAndNoTemporaryFile) {
  const std::string file = Path("big.txt");
  WriteFileAtomically(file, "old");
  // A file size limit makes write() fail (EFBIG) as a full disk would (ENOSPC).
  const int code = InChild([&] {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteFileAtomically(file, std::string(5000, 'x'));
    } catch (const std::runtime_error& e) {
      return Contains(e.what(), "big.txt") && Contains(e.what(), "too large") ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(ReadTextFile(file, "out"), "old");
  EXPECT_EQ(Names(), std::vector<std::string>{"big.txt"});
}

TEST_F(SafeFiles, StaleTemporaryFilesAreRemoved) {
  WriteFileAtomically(Path("keep.txt"), "k");
  WriteFileAtomically(Path(".keep.txt.tmp-123-0"), "half");  // what a kill leaves
  WriteFileAtomically(Path(".other"), "not ours");
  RemoveStaleTempFiles(dir_.string());
  EXPECT_EQ(Names(), (std::vector<std::string>{".other", "keep.txt"}));
}

TEST(StandardOutput, AFailedWriteIsAnError) {
  const int code = InChild([] {
    if (freopen("/dev/full", "w", stdout) == nullptr) return 3;
    std::cout << std::string(100000, 'x') << "\n";
    try {
      FlushStandardOutput();
    } catch (const std::runtime_error& e) {
      return Contains(e.what(), "standard output") ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(code, 0);
}

TEST_F(SafeFiles, ASecondProcessIsRefusedTheFolderNamingTheHolder) {
  const std::string folder = dir_.string();
  int to_child[2], from_child[2];
  ASSERT_EQ(pipe(to_child), 0);
  ASSERT_EQ(pipe(from_child), 0);
  std::cout.flush();
  const pid_t holder = fork();
  if (holder == 0) {  // takes the lock, says so, waits to be told to go
    {
      const FolderLock lock(folder);
      char c = 'l';
      if (write(from_child[1], &c, 1) != 1) _exit(3);
      if (read(to_child[0], &c, 1) != 1) _exit(4);
    }
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(from_child[0], &c, 1), 1);
  try {
    const FolderLock second(folder);
    ADD_FAILURE() << "two processes held one folder's lock";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_TRUE(Contains(m, "in use by another run")) << m;
    EXPECT_TRUE(Contains(m, "pid " + std::to_string(holder))) << m;
    EXPECT_TRUE(Contains(m, " host ") && Contains(m, " started ")) << m;
  }
  ASSERT_EQ(write(to_child[1], &c, 1), 1);
  int status = 0;
  waitpid(holder, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  // Released: it can be taken now, and a second lock in this process shares it.
  const FolderLock mine(folder);
  const FolderLock again(folder);
  EXPECT_TRUE(fs::exists(dir_ / FolderLock::kFileName));
  for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) close(fd);
}

TEST_F(SafeFiles, ALockLeftByAKilledProcessIsTakenOver) {
  const std::string folder = dir_.string();
  EXPECT_EQ(InChild([&] {
              const FolderLock lock(folder);
              kill(getpid(), SIGKILL);  // dies holding it; the kernel releases it
              return 1;
            }),
            -SIGKILL);
  EXPECT_TRUE(fs::exists(dir_ / FolderLock::kFileName));  // the file stays behind
  const FolderLock lock(folder);                          // and is simply taken
}

}  // namespace
}  // namespace pitchlab
