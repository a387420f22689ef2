// The commands that run one scene take one rank until its domain
// decomposition lands (docs/mpi.md).
#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"

namespace pdsim::cli {

void require_one_rank(const std::string& command) {
  if (ranks::count() <= 1) return;
  throw InputError("pdsim " + command +
                   ": not supported on several ranks yet: the domain decomposition of one scene (" +
                   std::to_string(ranks::count()) +
                   " ranks asked for); run it as one process, or spread a study over ranks with mpirun -np N pdsim "
                   "study (docs/mpi.md)");
}

}  // namespace pdsim::cli
