// The executor slots of one batch (batch_runner.h): `local` slots that play on this
// process's threads and `remote` ones that hand a job to another process
// (remote_play.h). The play stage takes a free slot for each job and gives it back when
// the game is in; the runner gives the pipeline as many threads as there are slots, so
// a slot is free whenever a job comes, except that a job which cannot travel waits for
// a local one. Which slot plays a job changes nothing in its game.
#pragma once

#include <condition_variable>
#include <mutex>
#include <vector>

namespace pitchlab {

class SlotPool {
 public:
  struct Slot {
    bool remote = false;
    int index = 0;  // among the local or among the remote slots
  };

  SlotPool(int local, int remote);
  // A free slot, waiting while there is none: a local one when one is free (local
  // threads answer at once), else a remote one unless `local_only`.
  Slot Acquire(bool local_only);
  void Release(const Slot& slot);

 private:
  std::mutex mu_;
  std::condition_variable freed_;
  std::vector<int> free_local_, free_remote_;  // indices, taken from the back
};

}  // namespace pitchlab
