#include "pdsim/materials/material_keys.hpp"

#include <cmath>

namespace pdsim {

void add_density_key(Schema& s) {
  s.real("density").with_unit("kg/m^3").positive().make_required().with_doc("mass density rho");
}

void add_fracture_keys(Schema& s) {
  s.real("fracture_toughness")
      .with_unit("Pa*sqrt(m)")
      .positive()
      .with_doc("K_Ic; Gc = K_Ic^2 / E (plane stress) or K_Ic^2 (1 - nu^2) / E (plane strain)");
  s.real("energy_release_rate").with_unit("J/m^2").positive().with_doc("Gc directly (instead of fracture_toughness)");
}

void add_cubic_keys(Schema& s) {
  s.real("C11").with_unit("Pa").positive().make_required().with_doc("cubic stiffness C11");
  s.real("C12").with_unit("Pa").make_required().with_doc("cubic stiffness C12");
  s.real("C44").with_unit("Pa").positive().make_required().with_doc("cubic stiffness C44");
  // No default value: a polycrystal's [microstructure] replaces it, and the
  // framework warns only when a user wrote both.  Absent means 0.
  s.real("orientation_deg")
      .with_unit("deg")
      .with_doc("single crystal: angle of the [100] axis from global x, counter-clockwise (theory.md §1); default 0");
}

void check_fracture_keys(const Params& material, const SceneContext& ctx, Diagnostics& diag) {
  const bool k = material.has("fracture_toughness"), g = material.has("energy_release_rate");
  if (k && g) {
    material.error(diag, "energy_release_rate", "give fracture_toughness or energy_release_rate, not both");
  }
  if (!ctx.damage_enabled || k || g || ctx.damage_critical_stretch) return;
  material.error(diag, "type",
                 "[damage] needs the material's fracture_toughness (K_Ic) or energy_release_rate (Gc), or "
                 "damage.critical_stretch");
}

FractureParameters read_fracture(const Params& m) {
  FractureParameters f;
  if (m.has("fracture_toughness")) f.toughness = m.real("fracture_toughness");
  if (m.has("energy_release_rate")) f.energy_release = m.real("energy_release_rate");
  return f;
}

double FractureParameters::gc(double E, double nu, Plane plane) const {
  if (energy_release) return *energy_release;
  if (!toughness) return std::nan("");
  const double K = *toughness;
  return plane == Plane::Stress ? K * K / E : K * K * (1.0 - nu * nu) / E;
}

}  // namespace pdsim
