#include "pdsim/materials/isotropic_bond_based.hpp"

#include <cmath>

#include "pdsim/materials/material_keys.hpp"
#include "pdsim/materials/physical_material.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

double bond_based_poisson(Plane plane) {
  return plane == Plane::Stress ? 1.0 / 3.0 : 0.25;
}

Schema isotropic_bond_based_schema() {
  Schema s;
  add_isotropic_material_keys(s);
  add_density_key(s);
  add_fracture_keys(s);
  return s;
}

void check_isotropic_bond_based(const PluginArgs& args, const std::string& model, Diagnostics& diag) {
  const Params& p = args.params;
  check_isotropic_material(p, false, diag);
  check_fracture_keys(p, args.scene, diag);
  const std::optional<double> nu = isotropic_input(p).nu;
  const double want = bond_based_poisson(args.scene.plane);
  if (nu && std::abs(*nu - want) > 1e-6) {
    diag.warning(p.key_path("type") + " = '" + model + "' fixes Poisson's ratio at " + format_sig(want, 6) +
                 " in plane " + (args.scene.plane == Plane::Stress ? "stress" : "strain") +
                 " (theory.md §3.3): the material's nu = " + format_sig(*nu, 4) +
                 " is not represented, its E is; pdsim compare reports this model error against the material "
                 "as stated (use osb_isotropic for a free Poisson's ratio)");
  }
}

}  // namespace pdsim
