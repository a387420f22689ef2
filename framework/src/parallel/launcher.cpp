// What the launcher asked for, read from the variables it sets in each
// process's environment (OpenMPI, then PMIx and PMI launchers such as
// MPICH's Hydra and Slurm's srun).
#include <cstdlib>
#include <string>

#include "pdsim/parallel/ranks.hpp"

namespace pdsim::ranks {

int launcher_rank_count() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"}) {
    if (const char* v = std::getenv(name); v && *v) {
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (end && *end == '\0' && n >= 1) return static_cast<int>(n);
    }
  }
  return 0;
}

}  // namespace pdsim::ranks
