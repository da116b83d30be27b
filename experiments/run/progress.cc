#include "experiments/run/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>

namespace pitchlab {
namespace {

// Columns of the terminal on stderr (100 when it cannot be asked).
int TerminalColumns() {
  winsize w{};
  if (ioctl(fileno(stderr), TIOCGWINSZ, &w) == 0 && w.ws_col >= 20) return w.ws_col;
  return 100;
}

}  // namespace

Progress::Progress(std::string label, std::int64_t total, bool enabled,
                   double plain_interval)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0),
      plain_interval_(plain_interval),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() { Finish(); }

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Progress::Due() {
  if (!enabled_) return false;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if ((tty_ && since >= 0.2) || (!tty_ && since >= plain_interval_)) {
    last_print_ = now;
    return true;
  }
  return false;
}

void Progress::Done(std::int64_t n, const std::string& status) {
  std::lock_guard<std::mutex> lock(mu_);
  done_ += n;
  if (!status.empty()) status_ = status;
  if (Due()) Print(false);
}

void Progress::Done(std::int64_t n, const StatusFn& status) {
  std::lock_guard<std::mutex> lock(mu_);
  done_ += n;
  if (!Due()) return;
  if (status) status_ = status();
  Print(false);
}

void Progress::Finish(const std::string& status) {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  if (!status.empty()) status_ = status;
  if (enabled_ && total_ > 0) Print(true);
}

void Progress::Print(bool final_line) {
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  char head[256];
  std::snprintf(head, sizeof head, "%s: %lld/%lld games, %.2f games/s, %s %.0f s",
                label_.c_str(), static_cast<long long>(done_),
                static_cast<long long>(total_), rate, final_line ? "took" : "ETA",
                final_line ? elapsed : eta);
  std::string line = head;
  if (!status_.empty()) line += " | " + status_;
  // On a terminal a line longer than the width would wrap and break the redraw.
  if (tty_) {
    const std::size_t width = static_cast<std::size_t>(TerminalColumns()) - 1;
    if (line.size() > width) {
      line.resize(width);
      // Never leave half a UTF-8 character (specs may hold any text).
      while (!line.empty() && (static_cast<unsigned char>(line.back()) & 0x80) != 0) {
        line.pop_back();
      }
    }
  }
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r\033[K" : "", line.c_str(),
               (tty_ && !final_line) ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace pitchlab
