#include "pdsim/materials/cubic_crystal.hpp"

namespace pdsim {

CubicCrystal CubicCrystal::from(const Params& m, const SceneContext& scene) {
  CubicCrystal c;
  c.C11 = m.real("C11");
  c.C12 = m.real("C12");
  c.C44 = m.real("C44");
  c.plane = scene.plane;
  c.Q = cubic_stiffness(c.C11, c.C12, c.C44, scene.plane);
  c.fracture = read_fracture(m);
  return c;
}

double CubicCrystal::gc(double psi) const {
  return fracture.gc(cubic_directional_modulus(C11, C12, C44, psi), in_plane_poisson(), plane);
}

}  // namespace pdsim
