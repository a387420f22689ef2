#pragma once
// What the isotropic bond-based materials (bb_isotropic, the pmb_conical
// example) share: a pair potential has one elastic constant, so its
// Poisson's ratio is its own (theory.md §3.3), and its scene keys.
#include <string>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/schema.hpp"
#include "pdsim/plugin/plugin_api.hpp"

namespace pdsim {

// 1/3 in plane stress, 1/4 in plane strain.
double bond_based_poisson(Plane plane);
// The isotropic elastic keys, density and fracture keys.
Schema isotropic_bond_based_schema();
// Checks those keys, and warns when a stated Poisson's ratio is not the
// model's own: its E is represented, its nu is not (pdsim compare reports
// the model error).  `model` names the material type in the warning.
void check_isotropic_bond_based(const PluginArgs& args, const std::string& model, Diagnostics& diag);

}  // namespace pdsim
