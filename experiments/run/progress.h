// Progress of long work on stderr: games done/total, games/s and ETA. On a terminal one
// line is redrawn in place; otherwise a plain line is printed at most every
// `plain_interval` seconds (and at the end), so logs stay short. On a terminal the
// status is cut so the line fits its width (100 columns when unknown). Wall-clock time is
// used only here, for display; it never reaches an outcome.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace pitchlab {

class Progress {
 public:
  Progress(std::string label, std::int64_t total, bool enabled = true,
           double plain_interval = 10.0);
  ~Progress();
  using StatusFn = std::function<std::string()>;
  // Called by any thread when one unit of work ends; `status` is an optional short
  // text (e.g. current standings) shown after the counts.
  void Done(std::int64_t n = 1, const std::string& status = "");
  // The same, with a status made only when a line is about to be printed (standings
  // cost more than a game's bookkeeping; lines are printed a few times a second at
  // most). `status` runs on the calling thread, under the progress lock.
  void Done(std::int64_t n, const StatusFn& status);
  // Prints the last line (once); a non-empty `status` replaces the last status shown.
  void Finish(const std::string& status = "");
  double ElapsedSeconds() const;

 private:
  bool Due();
  void Print(bool final_line);

  std::string label_;
  std::int64_t total_;
  std::int64_t done_ = 0;
  bool enabled_;
  bool tty_;
  bool finished_ = false;
  double plain_interval_;
  std::string status_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::mutex mu_;
};

}  // namespace pitchlab
