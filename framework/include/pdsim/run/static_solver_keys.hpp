#pragma once
// Moved to pdsim/interfaces/static_solver_keys.hpp (plugins include nothing
// from pdsim/run); kept so that older includes still compile.
#include "pdsim/interfaces/static_solver_keys.hpp"
