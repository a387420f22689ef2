#pragma once
// The processes of one pdsim command: this process alone, or the ranks of an
// MPI job started by mpirun (docs/mpi.md).  Built with MPI (PDSIM_MPI) the
// functions talk to the MPI library; built without it they describe a job of
// one rank, and sending or receiving is a logic error.  MPI is only started
// when the launcher (mpirun) asked for it, so a plain `pdsim run` never pays
// for MPI's start-up.
#include <cstdint>
#include <string>
#include <vector>

namespace pdsim::ranks {

// Whether this build can run on several ranks.
bool built_with_mpi();
// This process's rank (0 on one process) and the number of ranks (1).
int rank();
int count();
inline bool is_root() {
  return rank() == 0;
}

// A text message from another rank.
struct Message {
  int from = -1;
  std::string text;
};
// Sends text to rank `to` under a tag.
void send(int to, int tag, const std::string& text);
// Waits for the next message under the tag from any rank.  The wait sleeps
// between polls, so a rank that only coordinates leaves its core to the
// ranks that compute (OpenMPI's blocking receive would spin on it).
Message receive_any(int tag);
// Collectives of the ranks of one run (every rank calls them in the same
// order).  gather_all: every rank's values, concatenated in rank order, on
// every rank.  max_all and sum_all: exact in any order.
std::vector<double> gather_all(const std::vector<double>& mine);
double max_all(double mine);
std::int64_t sum_all(std::int64_t mine);
// Every rank's bytes, concatenated in rank order, on rank 0; empty on the
// others.  For what rank 0 alone reads over the whole lattice (the crack
// metrics, the damage picture); at most 2^31 - 1 bytes in all (MPI's int
// counts).
std::vector<std::uint8_t> gather_to_root(const std::vector<std::uint8_t>& mine);
// Rank 0's bytes on every rank; the others' argument is ignored.  The same
// limit.
std::vector<std::uint8_t> broadcast_from_root(const std::vector<std::uint8_t>& root_bytes);
// Sends `send` to rank `to` and receives from rank `from` into `receive`
// (sized by the caller); a rank of -1 sends or receives nothing.
void exchange(int to, const std::vector<double>& send, int from, std::vector<double>& receive);

// Ends every rank of the job at once with the exit code: for a failure on
// one rank that the others cannot know of, so that none of them hangs.
[[noreturn]] void abort_all(int exit_code);

// Starts MPI where the launcher asked for it and stops it at the end of
// main(); one per program.  Throws InputError when the launcher asked for
// several ranks and this build has no MPI: the copies would otherwise run
// side by side into the same output folder.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

// The rank count mpirun (or another launcher) asked for, from the
// environment it gives its processes; 0 when not launched by one.
int launcher_rank_count();

}  // namespace pdsim::ranks
