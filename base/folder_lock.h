// An exclusive lock on an output folder, so that two runs never write into one folder
// at once (their streams would interleave into duplicate and torn lines).
//
// The lock is flock(LOCK_EX | LOCK_NB) on DIR/.lock, a file holding "pid P host H
// started T command C" of the holder (T in UTC). A second process asking for it is
// refused at once with that text; the kernel releases the lock when the holder exits,
// however it exits (kill -9 included), so a stale .lock file from a killed run is simply
// taken over. Within one process the lock is shared: a FolderLock taken while another
// FolderLock of the same folder is alive (the runner, then the stream inside it) just
// adds a reference.
#pragma once

#include <memory>
#include <string>

namespace pitchlab {

class FolderLock {
 public:
  // Locks `dir` (which must exist). Throws std::runtime_error
  //   "output folder 'DIR' is in use by another run (pid 123 host h started
  //   2024-05-01T12:00:00Z command pitchlab run ...); wait for it to finish, or use
  //   another output folder"
  // when another process holds it, or naming the reason when .lock cannot be made.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // The name of the lock file inside the folder.
  static constexpr const char* kFileName = ".lock";

  struct Held;  // one locked file, shared by the FolderLocks of this process

 private:
  std::shared_ptr<Held> held_;
};

// "pid P host H started T command C" of this process (the text a lock file holds).
std::string ProcessDescription();

}  // namespace pitchlab
