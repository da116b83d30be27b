// Files as text, read and written safely: every file pitchlab reads is bounded in size
// (so /dev/zero or a huge file is an error, not a memory blow-up), and every file it
// writes is replaced atomically and durably, or not at all.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace pitchlab {

// The default bound of ReadTextFile; configs and parameter files pass smaller ones.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;  // 64 MiB

// The whole content of `path`, at most `max_bytes` of it. Throws std::runtime_error
// "cannot read WHAT 'PATH': REASON" (e.g. WHAT = "experiment config") when it cannot be
// opened or read, is a directory, or holds more than `max_bytes` (a FIFO or device is
// read up to the bound, so `pitchlab run /dev/zero` stops at once).
std::string ReadTextFile(const std::string& path, const std::string& what,
                         std::size_t max_bytes = kMaxTextFileBytes);

// What WriteFileAtomically may write to besides regular files.
enum class WriteTarget {
  // Create or replace a regular file; refuse a symbolic link, a device, a FIFO or a
  // directory at `path` (files of an output folder: nothing there may lead out of it).
  kRegularFile,
  // The same, but an existing character device or FIFO (also through a symbolic link,
  // such as /dev/stdout) is written into directly, never replaced: for a file the user
  // named on the command line (`--out /dev/null` must not replace /dev/null).
  kAlsoDevice,
};

// Writes `data` to `path` so that a reader (or a kill, or a power cut) sees the old
// content or the new, never a mix: a new temporary file beside it (".NAME.tmp-PID-N",
// created exclusively, never through a link), every byte written and checked, fsync,
// rename over `path`, fsync of the folder. On any failure the temporary file is removed
// and std::runtime_error names the file and the reason ("No space left on device").
void WriteFileAtomically(const std::string& path, std::string_view data,
                         WriteTarget target = WriteTarget::kRegularFile);

// Removes the temporary files WriteFileAtomically leaves when the process is killed
// mid-write (".NAME.tmp-PID-N" in `dir`). Call only while holding the folder's lock
// (base/folder_lock.h): then no other writer can be using them.
void RemoveStaleTempFiles(const std::string& dir);

// Low-level helpers on file descriptors, each throwing std::runtime_error
// "WHAT 'PATH': REASON" on failure.
// Opens an existing regular file for appending (O_APPEND), never through a symbolic
// link; refuses anything but a regular file.
int OpenRegularForAppend(const std::string& path);
// Writes all of `data` (retrying short writes and EINTR).
void WriteAll(int fd, std::string_view data, const std::string& path);
// fsync(2).
void SyncFile(int fd, const std::string& path);
// close(2), checked (NFS and some disks report write errors only here).
void CloseFile(int fd, const std::string& path);

// Flushes std::cout and stdout and checks that everything printed reached its
// destination; throws std::runtime_error "cannot write to standard output: REASON"
// (e.g. into /dev/full, or a closed pipe) otherwise.
void FlushStandardOutput();

}  // namespace pitchlab
