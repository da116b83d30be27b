#include "experiments/run/slot_pool.h"

namespace pitchlab {

SlotPool::SlotPool(int local, int remote) {
  // Taken from the back: slot 0 first.
  for (int i = local - 1; i >= 0; --i) free_local_.push_back(i);
  for (int i = remote - 1; i >= 0; --i) free_remote_.push_back(i);
}

SlotPool::Slot SlotPool::Acquire(bool local_only) {
  std::unique_lock<std::mutex> lock(mu_);
  freed_.wait(lock, [&] {
    return !free_local_.empty() || (!local_only && !free_remote_.empty());
  });
  std::vector<int>& from = !free_local_.empty() ? free_local_ : free_remote_;
  const Slot slot{&from == &free_remote_, from.back()};
  from.pop_back();
  return slot;
}

void SlotPool::Release(const Slot& slot) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    (slot.remote ? free_remote_ : free_local_).push_back(slot.index);
  }
  freed_.notify_all();
}

}  // namespace pitchlab
