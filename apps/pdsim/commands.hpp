#pragma once
#include "cli.hpp"

namespace pdsim {
class Registry;
}

namespace pdsim::cli {

int command_plugins(const Registry& registry, const Options& o);
int command_compare(const Registry& registry, const Options& o);

}  // namespace pdsim::cli
