#pragma once
// Stable time step of explicit dynamics (theory.md §7), from the model's
// linearised operator: Lanczos for lambda_max(M^-1 K), Gershgorin as the safe
// bound.
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/model/model.hpp"

namespace pdsim {

StableStep estimate_stable_step(Model& model);

}  // namespace pdsim
