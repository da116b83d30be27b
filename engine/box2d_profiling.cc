#include "engine/box2d_profiling.h"

#include <box2d/b2_timer.h>
#include <sys/time.h>

#include <atomic>

namespace pitchlab {
namespace {
std::atomic<bool> profiling{false};
}  // namespace

void SetBox2dProfiling(bool on) { profiling.store(on, std::memory_order_relaxed); }
bool Box2dProfiling() { return profiling.load(std::memory_order_relaxed); }

}  // namespace pitchlab

// The definitions that stand in for libbox2d's (see the header). With profiling on they
// do what Box2D 2.4.1's Linux timer does; off, they cost a load and a branch and report
// 0 ms. The engine's link options force this object into every program that uses the
// engine (a static library member is otherwise linked only when our code names it).
b2Timer::b2Timer() { Reset(); }

void b2Timer::Reset() {
  if (!pitchlab::Box2dProfiling()) {
    m_start_sec = 0;
    m_start_usec = 0;
    return;
  }
  timeval t;
  gettimeofday(&t, nullptr);
  m_start_sec = static_cast<unsigned long long>(t.tv_sec);
  m_start_usec = static_cast<unsigned long long>(t.tv_usec);
}

float b2Timer::GetMilliseconds() const {
  if (!pitchlab::Box2dProfiling()) return 0.0f;
  timeval t;
  gettimeofday(&t, nullptr);
  const auto start_sec = static_cast<time_t>(m_start_sec);
  const auto start_usec = static_cast<suseconds_t>(m_start_usec);
  return 1000.0f * static_cast<float>(t.tv_sec - start_sec) +
         0.001f * static_cast<float>(t.tv_usec - start_usec);
}
