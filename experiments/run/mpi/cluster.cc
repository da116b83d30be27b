#include "experiments/run/mpi/cluster.h"

#ifndef PITCHLAB_HAVE_MPI

namespace pitchlab {

struct ClusterSession::Impl {};
ClusterSession::ClusterSession() = default;
ClusterSession::~ClusterSession() = default;
int ClusterSession::Serve() { return 0; }

std::string ClusterVersionText() {
  return "MPI: not built in (Open MPI was not found at build time): runs use one "
         "machine's cores; install libopenmpi-dev and rebuild to run across a cluster";
}

}  // namespace pitchlab

#else

#include <fmt/format.h>
#include <mpi.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "engine/match_config_json.h"
#include "experiments/run/mpi/wire.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/play_game.h"
#include "experiments/run/remote_play.h"

namespace pitchlab {
namespace {

enum Tag : int { kJobs = 1, kResults = 2, kCancel = 3, kShutdown = 4, kBye = 5 };

// How long a coordinating thread sleeps between looks at its messages: briefly after
// something happened, up to 4 ms while nothing does, so that it costs its rank almost
// no CPU (Open MPI's blocking calls would spin) while games last seconds.
class Backoff {
 public:
  void Reset() { wait_ = kMin; }
  std::chrono::microseconds Next() {
    const auto w = wait_;
    wait_ = std::min(2 * wait_, kMax);
    return w;
  }

 private:
  static constexpr std::chrono::microseconds kMin{100}, kMax{4000};
  std::chrono::microseconds wait_ = kMin;
};

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

void Check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int n = 0;
  MPI_Error_string(code, text, &n);
  throw std::runtime_error(fmt::format("MPI: {} failed: {}", what, std::string(text, n)));
}

// This thread's CPU time, to the nanosecond (getrusage counts in scheduler ticks, too
// coarse for the microseconds a message takes).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Sends without blocking, keeping each message's bytes until MPI is done with them (a
// blocking send of a large message could wait for a rank that is itself sending).
class Outbox {
 public:
  void Send(int to, int tag, std::string bytes) {
    sent_.push_back({MPI_REQUEST_NULL, std::move(bytes)});
    Sent& s = sent_.back();
    Check(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, to, tag,
                    MPI_COMM_WORLD, &s.request),
          "MPI_Isend");
    ++messages_;
  }
  void Reap() {
    for (auto it = sent_.begin(); it != sent_.end();) {
      int done = 0;
      Check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
      it = done ? sent_.erase(it) : std::next(it);
    }
  }
  void WaitAll() {
    for (Sent& s : sent_) MPI_Wait(&s.request, MPI_STATUS_IGNORE);
    sent_.clear();
  }
  std::int64_t messages() const { return messages_; }

 private:
  struct Sent {
    MPI_Request request;
    std::string bytes;
  };
  std::list<Sent> sent_;
  std::int64_t messages_ = 0;
};

// The next message from `from` (MPI_ANY_SOURCE) if one is there.
std::optional<std::pair<MPI_Status, std::string>> Receive(int from) {
  int flag = 0;
  MPI_Status status;
  Check(MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  Check(MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return std::make_pair(status, std::move(bytes));
}

}  // namespace

// Rank 0's RemotePlayer: plays on its own threads and hands batches to the other ranks;
// the calling thread coordinates (messages, the in-order sink) and mostly sleeps.
class ClusterPlayer : public RemotePlayer {
 public:
  ClusterPlayer(int size, std::vector<int> cores) : size_(size), cores_(std::move(cores)) {}
  std::int64_t Run(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                   const BatchOptions& options, const PlayedSink& sink) override;
  void Shutdown();
  void PrintStats() const;

 private:
  struct Done {
    Job job;
    PlayedGame game;
    bool remote = false;
  };

  int size_;
  std::vector<int> cores_;  // default thread count of each rank
  Outbox outbox_;
  std::uint64_t run_ = 0;
  std::int64_t received_ = 0;
  std::vector<std::int64_t> games_by_rank_ = std::vector<std::int64_t>(size_, 0);
  // CPU time of the coordinating thread: all of it, and the part spent on work (messages,
  // the sink) rather than on looking for messages while there were none.
  double cpu_ = 0, busy_cpu_ = 0, wall_ = 0;
};

std::int64_t ClusterPlayer::Run(std::int64_t count,
                                const std::function<Job(std::int64_t)>& job_at,
                                const BatchOptions& options, const PlayedSink& sink) {
  const double cpu0 = ThreadCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::uint64_t run = ++run_;
  const int local_threads =
      options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  int batch_env = 0;
  if (const char* b = std::getenv("PITCHLAB_MPI_BATCH")) batch_env = std::atoi(b);
  std::vector<int> batch(size_, 0), in_flight(size_, 0);
  int slots = local_threads;
  for (int w = 1; w < size_; ++w) {
    const int threads = options.threads > 0 ? options.threads : cores_[w];
    batch[w] = batch_env > 0 ? batch_env : std::max(1, threads);
    slots += 2 * batch[w];
  }
  // Games finished ahead of the first unreported one wait here; bounded like the
  // pipeline's tokens, so memory does not grow with a slow game at the head.
  const std::int64_t ahead_limit = 2 * static_cast<std::int64_t>(slots);

  std::mutex mu;
  std::condition_variable wake_main, wake_local;
  std::map<std::int64_t, Done> done;
  std::map<std::int64_t, Job> remote_jobs;  // handed to another rank, by k
  std::int64_t next = 0, reported = 0;
  bool stop = false;
  std::exception_ptr error;

  auto can_take = [&] { return !stop && next < count && next - reported < ahead_limit; };

  std::vector<std::thread> local;
  for (int t = 0; t < local_threads; ++t) {
    local.emplace_back([&] {
      std::unique_lock<std::mutex> lock(mu);
      for (;;) {
        wake_local.wait(lock, [&] { return stop || next >= count || can_take(); });
        if (stop || next >= count) return;
        const std::int64_t k = next++;
        Done d{job_at(k), {}, false};
        lock.unlock();
        try {
          d.game = PlayJob(d.job, options);
        } catch (...) {
          lock.lock();
          if (!error) error = std::current_exception();
          stop = true;
          wake_main.notify_one();
          return;
        }
        lock.lock();
        done.emplace(k, std::move(d));
        wake_main.notify_one();
      }
    });
  }

  std::map<const MatchConfig*, std::string> match_json;
  auto dispatch = [&] {
    for (int w = 1; w < size_; ++w) {
      if (2 * batch[w] - in_flight[w] < batch[w]) continue;
      WireWriter msg;
      std::int64_t n = 0;
      WireWriter jobs;
      {
        std::lock_guard<std::mutex> lock(mu);
        while (n < batch[w] && can_take()) {
          const std::int64_t k = next++;
          Job job = job_at(k);
          auto [it, fresh] = match_json.try_emplace(job.match.get());
          if (fresh) it->second = MatchConfigJson(*job.match);
          jobs.I64(k);
          WireWriter one;
          WriteJob(one, job, it->second);
          jobs.Str(one.bytes());
          remote_jobs.emplace(k, std::move(job));
          ++n;
        }
      }
      if (n == 0) return;
      msg.U64(run);
      msg.I64(options.threads);
      msg.I64(batch[w]);
      msg.I64(n);
      std::string bytes = msg.Take() + jobs.bytes();
      outbox_.Send(w, kJobs, std::move(bytes));
      in_flight[w] += static_cast<int>(n);
    }
  };

  auto receive = [&] {
    bool any = false;
    while (auto m = Receive(MPI_ANY_SOURCE)) {
      any = true;
      const int from = m->first.MPI_SOURCE;
      if (m->first.MPI_TAG != kResults) {
        throw std::runtime_error(fmt::format("cluster: rank 0 got message tag {} from rank {}",
                                             m->first.MPI_TAG, from));
      }
      ++received_;
      WireReader r(m->second);
      if (r.U64() != run) continue;  // a result of a run already over (stopped)
      const std::int64_t n = r.I64();
      std::lock_guard<std::mutex> lock(mu);
      for (std::int64_t i = 0; i < n; ++i) {
        const std::int64_t k = r.I64();
        --in_flight[from];
        auto it = remote_jobs.find(k);
        if (it == remote_jobs.end()) {
          throw std::runtime_error(
              fmt::format("cluster: rank {} returned job {} it was not given", from, k));
        }
        Done d{std::move(it->second), {}, true};
        remote_jobs.erase(it);
        if (r.U64() == 0) {
          const std::string what = r.Str();
          if (!error) {
            error = std::make_exception_ptr(std::runtime_error(fmt::format(
                "rank {} failed to play game {} ({} vs {}, seed {}): {}", from,
                d.job.index, d.job.home_spec(), d.job.away_spec(), d.job.seed, what)));
          }
          stop = true;
          continue;
        }
        d.game.result = ReadResult(r);
        ++games_by_rank_[from];
        done.emplace(k, std::move(d));
      }
    }
    return any;
  };

  // Reports the finished games that are next in job order.
  auto report = [&] {
    std::unique_lock<std::mutex> lock(mu);
    bool any = false;
    for (auto it = done.find(reported); !stop && it != done.end(); it = done.find(reported)) {
      Done d = std::move(it->second);
      done.erase(it);
      lock.unlock();
      any = true;
      if (d.remote && !d.game.result.forfeit) {
        // Another rank played it without a replay: record the kept ones here.
        const std::optional<bool> before = options.keep_replays.SelectsBeforePlay(d.job.index);
        if (before.value_or(false) ||
            (!before.has_value() &&
             options.keep_replays.Selects(d.job.index, FactsOf(d.game.result)))) {
          d.game.replay = RecordGame(d.job, d.game.result.hash);
        }
      }
      if (!d.remote) ++games_by_rank_[0];
      if (d.game.replay) {
        WriteKeptReplay(*d.game.replay, d.job, d.game.result.hash, options.replay_dir);
      }
      const bool go_on = sink(d.job, d.game.result);
      lock.lock();
      ++reported;
      if (!go_on) stop = true;
    }
    if (any) wake_local.notify_all();
    return any;
  };

  Backoff backoff;
  try {
    for (;;) {
      const double t0 = ThreadCpuSeconds();
      outbox_.Reap();
      const std::int64_t sent = outbox_.messages();
      bool busy = receive();
      dispatch();
      busy = report() || busy || outbox_.messages() != sent;
      if (busy) busy_cpu_ += ThreadCpuSeconds() - t0;
      std::unique_lock<std::mutex> lock(mu);
      if (error || stop || reported == count) break;
      if (busy || done.find(reported) != done.end()) {
        backoff.Reset();
        continue;
      }
      // A local game finishing wakes this at once; other ranks' messages are looked at
      // after the wait.
      wake_main.wait_for(lock, backoff.Next());
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu);
    if (!error) error = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mu);
    stop = true;
  }
  wake_local.notify_all();
  for (std::thread& t : local) t.join();
  // Ranks still holding jobs of this run drop them (a decided SPRT, an error).
  for (int w = 1; w < size_; ++w) {
    if (in_flight[w] <= 0) continue;
    WireWriter msg;
    msg.U64(run);
    outbox_.Send(w, kCancel, msg.Take());
  }
  cpu_ += ThreadCpuSeconds() - cpu0;
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (error) std::rethrow_exception(error);
  return reported;
}

// Every rank is told to stop, and what each still sends (results of a stopped run) is
// received until its goodbye -- MPI keeps a sender's messages in order -- so no rank
// waits at exit for a send that nobody receives.
void ClusterPlayer::Shutdown() {
  for (int w = 1; w < size_; ++w) outbox_.Send(w, kShutdown, std::string());
  Backoff backoff;
  for (int byes = 0; byes < size_ - 1;) {
    outbox_.Reap();
    if (auto m = Receive(MPI_ANY_SOURCE)) {
      if (m->first.MPI_TAG == kBye) ++byes;
      backoff.Reset();
    } else {
      std::this_thread::sleep_for(backoff.Next());
    }
  }
  outbox_.WaitAll();
}

void ClusterPlayer::PrintStats() const {
  std::int64_t games = 0;
  std::string by_rank;
  for (int w = 0; w < size_; ++w) {
    games += games_by_rank_[w];
    by_rank += fmt::format("{}{}", w == 0 ? "" : " ", games_by_rank_[w]);
  }
  std::cerr << fmt::format(
      "pitchlab: cluster: ranks {} games {} by_rank [{}] messages_sent {} "
      "messages_received {} rank0_coordinator_cpu_s {:.4f} rank0_busy_cpu_s {:.4f} "
      "wall_s {:.3f}\n",
      size_, games, by_rank, outbox_.messages(), received_, cpu_, busy_cpu_, wall_);
}

// A rank >= 1: receives batches of jobs, plays them on its threads, sends the results.
struct ClusterSession::Impl {
  std::unique_ptr<ClusterPlayer> player;  // rank 0
};

namespace {

struct QueuedJob {
  std::uint64_t run;
  std::int64_t k;
  std::string bytes;  // decoded by the player that takes it
};

class Worker {
 public:
  explicit Worker(int rank) : rank_(rank), decoder_(rank) {}
  int Serve();

 private:
  void StartPlayers(int threads);
  void PlayerLoop();

  int rank_;
  JobDecoder decoder_;
  std::mutex mu_;
  std::condition_variable wake_;
  std::deque<QueuedJob> queue_;
  // Finished, not sent yet: (run, k, encoded outcome).
  std::vector<std::tuple<std::uint64_t, std::int64_t, std::string>> finished_;
  std::uint64_t cancelled_ = 0;  // runs up to this one are over
  bool shutdown_ = false;
  std::vector<std::thread> players_;
  int batch_ = 1;
};

void Worker::StartPlayers(int threads) {
  const int n = threads > 0 ? threads : tbb::info::default_concurrency();
  for (int t = 0; t < n; ++t) players_.emplace_back([this] { PlayerLoop(); });
}

void Worker::PlayerLoop() {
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
      const MatchResult result = PlayGame(job, false).result;
      out.U64(1);
      WriteResult(out, result);
    } catch (const std::exception& e) {
      out = WireWriter();
      out.U64(0);
      out.Str(e.what());
    }
    lock.lock();
    if (q.run > cancelled_) finished_.emplace_back(q.run, q.k, out.Take());
  }
}

int Worker::Serve() {
  Outbox outbox;
  Backoff backoff;
  for (;;) {
    outbox.Reap();
    bool busy = false;
    while (auto m = Receive(0)) {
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
        std::erase_if(finished_, [&](const auto& f) { return std::get<0>(f) <= cancelled_; });
        continue;
      }
      if (tag != kJobs) {
        throw std::runtime_error(fmt::format("cluster: rank {} got message tag {}", rank_, tag));
      }
      const std::uint64_t run = r.U64();
      const int threads = r.Int();
      const int batch = r.Int();
      const std::int64_t n = r.I64();
      if (players_.empty()) StartPlayers(threads);
      std::lock_guard<std::mutex> lock(mu_);
      batch_ = std::max(1, batch);
      for (std::int64_t i = 0; i < n; ++i) {
        const std::int64_t k = r.I64();
        // Decoded by the player that takes it (resolving a spec may take a while).
        queue_.push_back({run, k, r.Str()});
      }
      wake_.notify_all();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      // Results go back a batch at a time, or at once when this rank runs out of work.
      const bool send = !finished_.empty() &&
                        (static_cast<int>(finished_.size()) >= batch_ || queue_.empty());
      if (send) {
        // One message per run (a cancelled run's results were dropped already).
        std::map<std::uint64_t, std::pair<std::int64_t, std::string>> by_run;
        for (auto& [run, k, bytes] : finished_) {
          auto& [n, body] = by_run[run];
          WireWriter w;
          w.I64(k);
          body += w.Take() + bytes;
          ++n;
        }
        finished_.clear();
        for (auto& [run, nb] : by_run) {
          WireWriter head;
          head.U64(run);
          head.I64(nb.first);
          outbox.Send(0, kResults, head.Take() + nb.second);
        }
        busy = true;
      }
    }
    if (busy) {
      backoff.Reset();
    } else {
      std::this_thread::sleep_for(backoff.Next());
    }
  }
}

}  // namespace

ClusterSession::ClusterSession() {
  if (!LaunchedByMpi()) return;
  int provided = 0;
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    throw std::runtime_error(
        "MPI: this MPI library does not support MPI_THREAD_SERIALIZED, which pitchlab needs "
        "(one thread talks to the other ranks while others play)");
  }
  // Every rank's default thread count, so rank 0 sizes each rank's batches.
  int cores = tbb::info::default_concurrency();
  std::vector<int> all(static_cast<std::size_t>(size_), 0);
  Check(MPI_Gather(&cores, 1, MPI_INT, all.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
        "MPI_Gather");
  if (rank_ == 0 && size_ > 1) {
    impl_ = std::make_unique<Impl>();
    impl_->player = std::make_unique<ClusterPlayer>(size_, std::move(all));
    SetRemotePlayer(impl_->player.get());
  }
}

ClusterSession::~ClusterSession() {
  if (!initialised_) return;
  if (impl_ && impl_->player) {
    SetRemotePlayer(nullptr);
    try {
      impl_->player->Shutdown();
      if (const char* s = std::getenv("PITCHLAB_MPI_STATS"); s != nullptr && *s == '1') {
        impl_->player->PrintStats();
      }
    } catch (const std::exception& e) {
      std::cerr << "pitchlab: error: " << e.what() << "\n";
    }
  }
  MPI_Finalize();
}

int ClusterSession::Serve() {
  try {
    Worker worker(rank_);
    return worker.Serve();
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: rank " << rank_ << ": " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

std::string ClusterVersionText() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  MPI_Get_library_version(text, &n);
  std::string lib(text, static_cast<std::size_t>(n));
  if (const auto comma = lib.find(','); comma != std::string::npos) lib.resize(comma);
  return "MPI: " + lib +
         " (`mpirun -np N pitchlab ...` or srun spreads a run's games over N ranks)";
}

}  // namespace pitchlab

#endif
