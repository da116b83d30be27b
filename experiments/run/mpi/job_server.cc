#include "experiments/run/mpi/job_server.h"

#ifdef PITCHLAB_HAVE_MPI

#include <fmt/format.h>
#include <tbb/info.h>

#include <algorithm>
#include <exception>
#include <map>
#include <stdexcept>
#include <utility>

#include "experiments/run/mpi/mpi_channel.h"
#include "experiments/run/play_game.h"

namespace pitchlab {

JobServer::~JobServer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    shutdown_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : players_) {
    if (t.joinable()) t.join();
  }
}

void JobServer::StartPlayers(int threads) {
  const int n = threads > 0 ? threads : tbb::info::default_concurrency();
  for (int t = 0; t < n; ++t) players_.emplace_back([this] { PlayerLoop(); });
}

void JobServer::PlayerLoop() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    wake_.wait(lock, [&] { return shutdown_ || !queue_.empty(); });
    if (shutdown_) return;
    QueuedJob q = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    WireWriter out;
    try {
      WireReader r(q.bytes);
      const Job job = decoder_.Read(r);
      const PlayedGame game = PlayGame(job, false);
      out.U64(1);
      WritePlayed(out, game);
    } catch (const std::exception& e) {
      out = WireWriter();
      out.U64(0);
      out.Str(e.what());
    }
    lock.lock();
    if (q.run > cancelled_) finished_.emplace_back(q.run, q.id, out.Take());
  }
}

void JobServer::Enqueue(WireReader& r) {
  const std::uint64_t run = r.U64();
  const int threads = r.Int();
  const int batch = r.Int();
  const std::int64_t n = r.I64();
  if (players_.empty()) StartPlayers(threads);
  std::lock_guard<std::mutex> lock(mu_);
  batch_ = std::max(1, batch);
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t id = r.I64();
    // Decoded by the player that takes it (resolving a spec may take a while).
    queue_.push_back({run, id, r.Str()});
  }
  wake_.notify_all();
}

bool JobServer::SendFinished(Outbox& outbox) {
  std::lock_guard<std::mutex> lock(mu_);
  // Games go back a batch at a time, or at once when this rank runs out of work.
  const bool due = !finished_.empty() &&
                   (static_cast<int>(finished_.size()) >= batch_ || queue_.empty());
  if (!due) return false;
  // One message per run (a cancelled run's games were dropped already).
  std::map<std::uint64_t, std::pair<std::int64_t, std::string>> by_run;
  for (auto& [run, id, bytes] : finished_) {
    auto& [n, body] = by_run[run];
    WireWriter w;
    w.I64(id);
    body += w.Take() + bytes;
    ++n;
  }
  finished_.clear();
  for (auto& [run, games] : by_run) {
    WireWriter head;
    head.U64(run);
    head.I64(games.first);
    outbox.Send(0, kResults, head.Take() + games.second);
  }
  return true;
}

int JobServer::Serve() {
  Outbox outbox;
  Backoff backoff;
  for (;;) {
    outbox.Reap();
    bool busy = false;
    while (auto m = ReceiveMpi(0)) {
      busy = true;
      const int tag = m->first.MPI_TAG;
      WireReader r(m->second);
      if (tag == kShutdown) {
        {
          std::lock_guard<std::mutex> lock(mu_);
          shutdown_ = true;
          queue_.clear();
        }
        wake_.notify_all();
        for (std::thread& t : players_) t.join();
        outbox.Send(0, kBye, std::string());  // after everything this rank sent
        outbox.WaitAll();
        return 0;
      }
      if (tag == kCancel) {
        const std::uint64_t run = r.U64();
        std::lock_guard<std::mutex> lock(mu_);
        cancelled_ = std::max(cancelled_, run);
        std::erase_if(queue_, [&](const QueuedJob& q) { return q.run <= cancelled_; });
        std::erase_if(finished_,
                      [&](const auto& f) { return std::get<0>(f) <= cancelled_; });
        continue;
      }
      if (tag != kJobs) {
        throw std::runtime_error(
            fmt::format("cluster: rank {} got message tag {}", rank_, tag));
      }
      Enqueue(r);
    }
    busy = SendFinished(outbox) || busy;
    if (busy) {
      backoff.Reset();
    } else {
      std::this_thread::sleep_for(backoff.Next());
    }
  }
}

}  // namespace pitchlab

#endif
