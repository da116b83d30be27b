#include "experiments/run/mpi/mpi_channel.h"

#ifdef PITCHLAB_HAVE_MPI

#include <fmt/format.h>

#include <ctime>
#include <iterator>
#include <stdexcept>

namespace pitchlab {

void CheckMpi(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int n = 0;
  MPI_Error_string(code, text, &n);
  throw std::runtime_error(fmt::format("MPI: {} failed: {}", what, std::string(text, n)));
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void Outbox::Send(int to, int tag, std::string bytes) {
  sent_.push_back({MPI_REQUEST_NULL, std::move(bytes)});
  Sent& s = sent_.back();
  CheckMpi(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, to, tag,
                     MPI_COMM_WORLD, &s.request),
           "MPI_Isend");
  ++messages_;
}

void Outbox::Reap() {
  for (auto it = sent_.begin(); it != sent_.end();) {
    int done = 0;
    CheckMpi(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    it = done ? sent_.erase(it) : std::next(it);
  }
}

void Outbox::WaitAll() {
  for (Sent& s : sent_) MPI_Wait(&s.request, MPI_STATUS_IGNORE);
  sent_.clear();
}

std::optional<std::pair<MPI_Status, std::string>> ReceiveMpi(int from) {
  int flag = 0;
  MPI_Status status;
  CheckMpi(MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  CheckMpi(MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                    MPI_COMM_WORLD, MPI_STATUS_IGNORE),
           "MPI_Recv");
  return std::make_pair(status, std::move(bytes));
}

}  // namespace pitchlab

#endif
