#pragma once
#include <string>
#include <vector>

#include "cli.hpp"

namespace pdsim {
class Registry;
}

namespace pdsim::cli {

int command_plugins(const Registry& registry, const Options& o);
// `pdsim keys`: the framework's own scene keys (plugin sections: `pdsim plugins NAME`).
int command_keys();
// Under mpirun the PD run is split over the ranks and the reference runs on
// rank 0 (docs/mpi.md "Compare over ranks").
int command_compare(const Registry& registry, const Options& o);
// argv: the command line as given, for the commands of report.md.
int command_study(const Registry& registry, const Options& o, const std::vector<std::string>& argv);

}  // namespace pdsim::cli
