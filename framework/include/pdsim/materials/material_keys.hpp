#pragma once
// Scene keys shared by several material plugins, and the readers of the
// fracture parameters (theory.md §6, eq. 27).
#include <optional>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/params/schema.hpp"
#include "pdsim/plugin/scene_context.hpp"

namespace pdsim {

void add_density_key(Schema& s);
void add_fracture_keys(Schema& s);
// C11, C12, C44 and orientation_deg: the same keys for osb_cubic and bb_cubic.
void add_cubic_keys(Schema& s);

// With damage on, exactly one of fracture_toughness / energy_release_rate is
// needed, unless damage.critical_stretch fixes s0 directly.
void check_fracture_keys(const Params& material, const SceneContext& ctx, Diagnostics& diag);

struct FractureParameters {
  std::optional<double> toughness;       // K_Ic, Pa sqrt(m)
  std::optional<double> energy_release;  // Gc, J/m^2
  bool given() const { return toughness || energy_release; }
  // Gc for a direction with Young's modulus E (plane stress K^2/E, plane
  // strain K^2 (1 - nu^2)/E with nu the in-plane Poisson ratio).
  double gc(double E, double nu, Plane plane) const;
};
FractureParameters read_fracture(const Params& material);

}  // namespace pdsim
