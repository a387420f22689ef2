// The ranks of a build without MPI: always one.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"

namespace pdsim::ranks {

bool built_with_mpi() {
  return false;
}
int rank() {
  return 0;
}
int count() {
  return 1;
}

void send(int, int, const std::string&) {
  throw std::logic_error("ranks::send on a build without MPI");
}
Message receive_any(int) {
  throw std::logic_error("ranks::receive_any on a build without MPI");
}
std::vector<double> gather_all(const std::vector<double>& mine) {
  return mine;
}
double max_all(double mine) {
  return mine;
}
std::int64_t sum_all(std::int64_t mine) {
  return mine;
}
std::vector<std::uint8_t> gather_to_root(const std::vector<std::uint8_t>& mine) {
  return mine;
}
std::vector<std::uint8_t> broadcast_from_root(const std::vector<std::uint8_t>& root_bytes) {
  return root_bytes;
}
void exchange(int to, const std::vector<double>&, int from, std::vector<double>&) {
  if (to >= 0 || from >= 0) throw std::logic_error("ranks::exchange on a build without MPI");
}
void abort_all(int exit_code) {
  std::exit(exit_code);
}

Session::Session(int*, char***) {
  if (const int n = launcher_rank_count(); n > 1) {
    throw InputError("pdsim was built without MPI (PDSIM_MPI=OFF), but the launcher asked for " + std::to_string(n) +
                     " ranks: rebuild with OpenMPI installed (scripts/install-deps.sh), or run one process");
  }
}
Session::~Session() = default;

}  // namespace pdsim::ranks
