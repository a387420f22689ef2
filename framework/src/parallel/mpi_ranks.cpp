// The ranks of an MPI job (OpenMPI): MPI_COMM_WORLD, text messages.
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "pdsim/parallel/ranks.hpp"

namespace pdsim::ranks {

namespace {

bool g_started = false;
int g_rank = 0;
int g_count = 1;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

bool built_with_mpi() {
  return true;
}
int rank() {
  return g_rank;
}
int count() {
  return g_count;
}

void send(int to, int tag, const std::string& text) {
  if (!g_started) throw std::logic_error("ranks::send before MPI started");
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

Message receive_any(int tag) {
  if (!g_started) throw std::logic_error("ranks::receive_any before MPI started");
  MPI_Status status;
  int ready = 0;
  // Polls with a short sleep: a case takes seconds, so a millisecond of
  // latency costs nothing, and a waiting rank takes no core.
  for (;;) {
    check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &ready, &status), "MPI_Iprobe");
    if (ready) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int size = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &size), "MPI_Get_count");
  Message m;
  m.from = status.MPI_SOURCE;
  m.text.resize(static_cast<std::size_t>(size));
  check(MPI_Recv(m.text.data(), size, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return m;
}

std::vector<double> gather_all(const std::vector<double>& mine) {
  if (!g_started) return mine;
  std::vector<int> counts(static_cast<std::size_t>(g_count)), at(static_cast<std::size_t>(g_count), 0);
  const int n = static_cast<int>(mine.size());
  check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  int total = 0;
  for (int r = 0; r < g_count; ++r) {
    at[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  check(MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  return all;
}

double max_all(double mine) {
  if (!g_started) return mine;
  double out = mine;
  check(MPI_Allreduce(&mine, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

std::int64_t sum_all(std::int64_t mine) {
  if (!g_started) return mine;
  std::int64_t out = mine;
  check(MPI_Allreduce(&mine, &out, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

std::vector<std::uint8_t> gather_to_root(const std::vector<std::uint8_t>& mine) {
  if (!g_started) return mine;
  std::vector<int> counts(static_cast<std::size_t>(g_count)), at(static_cast<std::size_t>(g_count), 0);
  const int n = static_cast<int>(mine.size());
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::int64_t total = 0;
  for (int r = 0; r < g_count; ++r) {
    at[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += counts[static_cast<std::size_t>(r)];
  }
  if (total > std::numeric_limits<int>::max()) throw std::runtime_error("MPI: gather_to_root of more than 2^31 bytes");
  std::vector<std::uint8_t> all(g_rank == 0 ? static_cast<std::size_t>(total) : 0);
  check(MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  return all;
}

std::vector<std::uint8_t> broadcast_from_root(const std::vector<std::uint8_t>& root_bytes) {
  if (!g_started) return root_bytes;
  // The size first, so that every rank refuses an oversized one alike.
  std::int64_t n = g_rank == 0 ? static_cast<std::int64_t>(root_bytes.size()) : 0;
  check(MPI_Bcast(&n, 1, MPI_INT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  if (n > std::numeric_limits<int>::max()) throw std::runtime_error("MPI: broadcast_from_root of more than 2^31 bytes");
  std::vector<std::uint8_t> out = g_rank == 0 ? root_bytes : std::vector<std::uint8_t>(static_cast<std::size_t>(n));
  check(MPI_Bcast(out.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
}

void exchange(int to, const std::vector<double>& send, int from, std::vector<double>& receive) {
  if (!g_started) throw std::logic_error("ranks::exchange before MPI started");
  constexpr int kTag = 7;
  check(MPI_Sendrecv(send.data(), to >= 0 ? static_cast<int>(send.size()) : 0, MPI_DOUBLE, to >= 0 ? to : MPI_PROC_NULL,
                     kTag, receive.data(), from >= 0 ? static_cast<int>(receive.size()) : 0, MPI_DOUBLE,
                     from >= 0 ? from : MPI_PROC_NULL, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Sendrecv");
}

void abort_all(int exit_code) {
  if (g_started) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

Session::Session(int* argc, char*** argv) {
  if (launcher_rank_count() == 0) return;
  // Only the main thread calls MPI; OpenMP threads compute between calls.
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_count);
}

Session::~Session() {
  if (g_started) MPI_Finalize();
  g_started = false;
}

}  // namespace pdsim::ranks
