#include "experiments/run/mpi/rank_slots.h"

#ifdef PITCHLAB_HAVE_MPI

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

#include "engine/match_config_json.h"
#include "experiments/run/mpi/wire.h"

namespace pitchlab {

RankSlots::RankSlots(int size, std::vector<int> cores)
    : size_(size),
      cores_(std::move(cores)),
      batch_(static_cast<std::size_t>(size), 0),
      queued_(static_cast<std::size_t>(size)),
      in_flight_(static_cast<std::size_t>(size), 0),
      games_by_rank_(static_cast<std::size_t>(size), 0) {}

RankSlots::~RankSlots() {
  if (link_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    wake_link_.notify_one();
    link_.join();
  }
}

int RankSlots::Open(int threads) {
  ++run_;
  threads_ = threads;
  int batch_env = 0;
  if (const char* b = std::getenv("PITCHLAB_MPI_BATCH")) batch_env = std::atoi(b);
  slot_rank_.clear();
  for (int w = 1; w < size_; ++w) {
    const int rank_threads = threads > 0 ? threads : cores_[w];
    batch_[w] = batch_env > 0 ? batch_env : std::max(1, rank_threads);
    slot_rank_.insert(slot_rank_.end(), static_cast<std::size_t>(2 * batch_[w]), w);
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto& q : queued_) q.clear();
    std::fill(in_flight_.begin(), in_flight_.end(), 0);
    waiting_.clear();
    cancelled_ = closing_ = false;
    link_error_ = nullptr;
  }
  opened_ = std::chrono::steady_clock::now();
  link_ = std::thread([this] { Link(); });
  return static_cast<int>(slot_rank_.size());
}

bool RankSlots::Travels(const Job& job) const { return JobTravels(job); }

const std::string& RankSlots::MatchJson(const std::shared_ptr<const MatchConfig>& match) {
  std::lock_guard<std::mutex> lock(match_mu_);
  auto [it, fresh] = match_json_.try_emplace(match.get());
  if (fresh) it->second = {match, MatchConfigJson(*match)};
  return it->second.second;
}

std::optional<PlayedGame> RankSlots::Play(int slot, const Job& job) {
  WireWriter bytes;
  WriteJob(bytes, job, MatchJson(job.match));  // on the calling thread: in parallel
  const int rank = slot_rank_.at(static_cast<std::size_t>(slot));
  Waiter w;
  std::unique_lock<std::mutex> lock(mu_);
  if (link_error_) std::rethrow_exception(link_error_);
  if (cancelled_) return std::nullopt;
  const std::int64_t id = next_id_++;
  queued_[rank].push_back({id, bytes.Take()});
  waiting_.emplace(id, &w);
  wake_link_.notify_one();
  w.cv.wait(lock, [&] { return w.done || cancelled_ || link_error_ != nullptr; });
  waiting_.erase(id);
  if (!w.done) {
    if (link_error_) std::rethrow_exception(link_error_);
    return std::nullopt;
  }
  if (!w.error.empty()) {
    throw std::runtime_error(
        fmt::format("rank {} failed to play game {} ({} vs {}, seed {}): {}", rank,
                    job.index, job.home_spec(), job.away_spec(), job.seed, w.error));
  }
  return std::move(w.game);
}

void RankSlots::Cancel() {
  std::lock_guard<std::mutex> lock(mu_);
  cancelled_ = true;
  for (auto& [id, w] : waiting_) w->cv.notify_one();
  wake_link_.notify_one();
}

void RankSlots::Close(const BatchTally& tally) {
  if (link_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    wake_link_.notify_one();
    link_.join();
  }
  games_by_rank_[0] += tally.local_games;
  cpu_ += tally.serial_cpu_seconds;
  busy_cpu_ += tally.serial_cpu_seconds;
  wall_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  {
    std::lock_guard<std::mutex> lock(match_mu_);
    match_json_.clear();
  }
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mu_);
    std::swap(error, link_error_);
  }
  if (error) std::rethrow_exception(error);
}

bool RankSlots::Due(int w) const {
  const std::size_t queued = queued_[w].size();
  if (queued == 0) return false;
  // A full batch, or a rank that holds less than a batch and would soon idle.
  return queued >= static_cast<std::size_t>(batch_[w]) || in_flight_[w] < batch_[w];
}

bool RankSlots::SendJobs() {
  std::vector<std::pair<int, std::vector<Queued>>> out;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (cancelled_) return false;
    for (int w = 1; w < size_; ++w) {
      if (!Due(w)) continue;
      in_flight_[w] += static_cast<int>(queued_[w].size());
      out.emplace_back(w, std::move(queued_[w]));
      queued_[w].clear();
    }
  }
  for (auto& [w, jobs] : out) {
    WireWriter msg;
    msg.U64(run_);
    msg.I64(threads_);
    msg.I64(batch_[w]);
    msg.I64(static_cast<std::int64_t>(jobs.size()));
    for (Queued& q : jobs) {
      msg.I64(q.id);
      msg.Str(q.bytes);
    }
    outbox_.Send(w, kJobs, msg.Take());
  }
  return !out.empty();
}

bool RankSlots::ReceiveGames() {
  bool any = false;
  while (auto m = ReceiveMpi(MPI_ANY_SOURCE)) {
    any = true;
    const int from = m->first.MPI_SOURCE;
    if (m->first.MPI_TAG != kResults) {
      throw std::runtime_error(fmt::format(
          "cluster: rank 0 got message tag {} from rank {}", m->first.MPI_TAG, from));
    }
    ++received_;
    WireReader r(m->second);
    if (r.U64() != run_) continue;  // games of a run already over (stopped)
    const std::int64_t n = r.I64();
    // Decoded before the lock: (id, game or the rank's error).
    std::vector<std::tuple<std::int64_t, std::optional<PlayedGame>, std::string>> games;
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int64_t id = r.I64();
      if (r.U64() != 0) {
        games.emplace_back(id, ReadPlayed(r), std::string());
      } else {
        games.emplace_back(id, std::nullopt, r.Str());
      }
    }
    std::lock_guard<std::mutex> lock(mu_);
    for (auto& [id, game, error] : games) {
      --in_flight_[from];
      const auto it = waiting_.find(id);
      if (it == waiting_.end()) {
        if (cancelled_) continue;  // its thread has gone: the run stopped
        throw std::runtime_error(
            fmt::format("cluster: rank {} returned job {} it was not given", from, id));
      }
      Waiter& w = *it->second;
      w.done = true;
      w.game = std::move(game);
      w.error = std::move(error);
      if (w.game) ++games_by_rank_[from];
      w.cv.notify_one();
      waiting_.erase(it);
    }
  }
  return any;
}

void RankSlots::Link() {
  const double cpu0 = ThreadCpuSeconds();
  Backoff backoff;
  try {
    for (;;) {
      const double t0 = ThreadCpuSeconds();
      outbox_.Reap();
      bool busy = ReceiveGames();
      busy = SendJobs() || busy;
      if (busy) busy_cpu_ += ThreadCpuSeconds() - t0;
      std::unique_lock<std::mutex> lock(mu_);
      if (closing_) break;
      if (busy) {
        backoff.Reset();
        continue;
      }
      // A queued job wakes this at once; the ranks' messages are looked at after the
      // wait.
      wake_link_.wait_for(lock, backoff.Next(), [&] {
        if (closing_) return true;
        for (int w = 1; w < size_; ++w) {
          if (!cancelled_ && Due(w)) return true;
        }
        return false;
      });
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    link_error_ = std::current_exception();
    for (auto& [id, w] : waiting_) w->cv.notify_one();
  }
  // Ranks still holding jobs of this run drop them (a decided SPRT, an error).
  try {
    for (int w = 1; w < size_; ++w) {
      if (in_flight_[w] <= 0) continue;
      WireWriter msg;
      msg.U64(run_);
      outbox_.Send(w, kCancel, msg.Take());
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!link_error_) link_error_ = std::current_exception();
  }
  cpu_ += ThreadCpuSeconds() - cpu0;
}

void RankSlots::Shutdown() {
  for (int w = 1; w < size_; ++w) outbox_.Send(w, kShutdown, std::string());
  Backoff backoff;
  for (int byes = 0; byes < size_ - 1;) {
    outbox_.Reap();
    if (auto m = ReceiveMpi(MPI_ANY_SOURCE)) {
      if (m->first.MPI_TAG == kBye) ++byes;
      backoff.Reset();
    } else {
      std::this_thread::sleep_for(backoff.Next());
    }
  }
  outbox_.WaitAll();
}

void RankSlots::PrintStats(std::ostream& out) const {
  std::int64_t games = 0;
  std::string by_rank;
  for (int w = 0; w < size_; ++w) {
    games += games_by_rank_[w];
    by_rank += fmt::format("{}{}", w == 0 ? "" : " ", games_by_rank_[w]);
  }
  out << fmt::format(
      "pitchlab: cluster: ranks {} games {} by_rank [{}] messages_sent {} "
      "messages_received {} rank0_coordinator_cpu_s {:.4f} rank0_busy_cpu_s {:.4f} "
      "wall_s {:.3f}\n",
      size_, games, by_rank, outbox_.messages(), received_, cpu_, busy_cpu_, wall_);
}

}  // namespace pitchlab

#endif
