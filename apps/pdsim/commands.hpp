#pragma once
#include <string>
#include <vector>

#include "cli.hpp"

namespace pdsim {
class Registry;
}

namespace pdsim::cli {

// `pdsim run` and `pdsim compare` take one process for now: under mpirun
// with several ranks, an InputError (docs/mpi.md).
void require_one_rank(const std::string& command);
int command_plugins(const Registry& registry, const Options& o);
// `pdsim keys`: the framework's own scene keys (plugin sections: `pdsim plugins NAME`).
int command_keys();
int command_compare(const Registry& registry, const Options& o);
// argv: the command line as given, for the commands of report.md.
int command_study(const Registry& registry, const Options& o, const std::vector<std::string>& argv);

}  // namespace pdsim::cli
