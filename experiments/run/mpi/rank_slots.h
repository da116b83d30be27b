// Rank 0's executor slots on the other ranks of an MPI run (experiments/run/
// remote_play.h; experiments/run/mpi/cluster.h). The batch runner's pipeline stays the
// only scheduler: a play-stage thread that takes remote slot s queues its job for the
// slot's rank and waits; a link thread -- the only one that calls MPI while a batch is
// open -- sends each rank its queued jobs and hands every game that comes back to the
// thread waiting for it. Each rank gets 2 x batch slots (a batch: one game per thread of
// that rank, or PITCHLAB_MPI_BATCH=<games>), so it always holds a batch to play while
// the games of the other go back; a rank's queued jobs go in one message once a batch of
// them waits, or at once while it holds less than a batch. Built only with MPI.
#pragma once

#ifdef PITCHLAB_HAVE_MPI

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "experiments/run/mpi/mpi_channel.h"
#include "experiments/run/remote_play.h"

namespace pitchlab {

class RankSlots : public RemoteSlots {
 public:
  // `size` ranks; `cores` holds every rank's default thread count.
  RankSlots(int size, std::vector<int> cores);
  ~RankSlots() override;

  int Open(int threads) override;
  bool Travels(const Job& job) const override;
  std::optional<PlayedGame> Play(int slot, const Job& job) override;
  void Cancel() override;
  void Close(const BatchTally& tally) override;

  // Every rank is told to stop, and what each still sends (games of a stopped run) is
  // received until its goodbye -- MPI keeps a sender's messages in order -- so no rank
  // waits at exit for a send that nobody receives. After the last Close.
  void Shutdown();
  // PITCHLAB_MPI_STATS=1: the games each rank played, the messages exchanged, and the
  // CPU time rank 0 spent coordinating -- its link thread and the pipeline's serial
  // stages (the in-order sink, the stream) -- all of it and the part spent on work
  // rather than on idle looks for messages.
  void PrintStats(std::ostream& out) const;

 private:
  struct Waiter {
    std::condition_variable cv;
    bool done = false;
    std::optional<PlayedGame> game;
    std::string error;  // what the rank said when the game failed there
  };
  struct Queued {
    std::int64_t id;
    std::string bytes;  // the job (WriteJob)
  };

  void Link();
  // The link thread's work: games in from the ranks, queued jobs out. True when it did
  // something.
  bool ReceiveGames();
  bool SendJobs();
  // Whether rank w's queued jobs are due to go (under mu_).
  bool Due(int w) const;
  const std::string& MatchJson(const std::shared_ptr<const MatchConfig>& match);

  const int size_;
  const std::vector<int> cores_;
  Outbox outbox_;  // the link thread's while a batch is open; Shutdown's after
  std::uint64_t run_ = 0;
  int threads_ = 0;             // the batch's --threads
  std::vector<int> batch_;      // games per message, by rank
  std::vector<int> slot_rank_;  // the rank of each remote slot

  std::mutex mu_;
  std::condition_variable wake_link_;
  std::vector<std::vector<Queued>> queued_;  // by rank: jobs not sent yet
  std::vector<int> in_flight_;               // by rank: sent, game not back yet
  std::map<std::int64_t, Waiter*> waiting_;  // by id: jobs queued or in flight
  std::int64_t next_id_ = 0;
  bool cancelled_ = false, closing_ = false;
  std::exception_ptr link_error_;
  std::thread link_;

  std::mutex match_mu_;
  // By config: the config (held, so no other can take its address) and its JSON.
  std::map<const MatchConfig*, std::pair<std::shared_ptr<const MatchConfig>, std::string>>
      match_json_;

  // Figures. The link thread's while it runs; read once it is joined.
  std::int64_t received_ = 0;
  std::vector<std::int64_t> games_by_rank_;
  double cpu_ = 0, busy_cpu_ = 0, wall_ = 0;  // (s)
  std::chrono::steady_clock::time_point opened_;
};

}  // namespace pitchlab

#endif
