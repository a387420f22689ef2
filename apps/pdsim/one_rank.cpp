// The commands that run scenes take one rank until they can use several
// (docs/mpi.md).
#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"

namespace pdsim::cli {

void require_one_rank(const std::string& command) {
  if (ranks::count() <= 1) return;
  throw InputError("pdsim " + command + ": not supported on several ranks yet (" + std::to_string(ranks::count()) +
                   " ranks asked for); run it as one process (docs/mpi.md)");
}

}  // namespace pdsim::cli
