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

#include <mpi.h>
#include <tbb/info.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "experiments/run/mpi/job_server.h"
#include "experiments/run/mpi/mpi_channel.h"
#include "experiments/run/mpi/rank_slots.h"
#include "experiments/run/remote_play.h"

namespace pitchlab {
namespace {

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace

struct ClusterSession::Impl {
  std::unique_ptr<RankSlots> slots;  // rank 0
};

ClusterSession::ClusterSession() {
  if (!LaunchedByMpi()) return;
  int provided = 0;
  CheckMpi(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided),
           "MPI_Init_thread");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    throw std::runtime_error(
        "MPI: this MPI library does not support MPI_THREAD_SERIALIZED, which pitchlab "
        "needs "
        "(one thread talks to the other ranks while others play)");
  }
  // Every rank's default thread count, so rank 0 sizes each rank's batches.
  int cores = tbb::info::default_concurrency();
  std::vector<int> all(static_cast<std::size_t>(size_), 0);
  CheckMpi(MPI_Gather(&cores, 1, MPI_INT, all.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
           "MPI_Gather");
  if (rank_ == 0 && size_ > 1) {
    impl_ = std::make_unique<Impl>();
    impl_->slots = std::make_unique<RankSlots>(size_, std::move(all));
    SetRemoteSlots(impl_->slots.get());
  }
}

ClusterSession::~ClusterSession() {
  if (!initialised_) return;
  if (impl_ && impl_->slots) {
    SetRemoteSlots(nullptr);
    try {
      impl_->slots->Shutdown();
      if (const char* s = std::getenv("PITCHLAB_MPI_STATS"); s != nullptr && *s == '1') {
        impl_->slots->PrintStats(std::cerr);
      }
    } catch (const std::exception& e) {
      std::cerr << "pitchlab: error: " << e.what() << "\n";
    }
  }
  MPI_Finalize();
}

int ClusterSession::Serve() {
  try {
    JobServer server(rank_);
    return server.Serve();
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
