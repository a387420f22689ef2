// Static solutions against closed forms (issue "Isotropic peridynamics core"):
// a plate on rollers under a uniform traction has the uniform strain
// eps = R^-1 (P, 0, 0), and ADR must reproduce it (the plate and its
// measured errors: physics/rollers.hpp; CG against ADR:
// plugins/integrators/cg_static/test/).
#include <gtest/gtest.h>

#include "physics/rollers.hpp"

namespace pdsim::test {
namespace {

TEST(Statics, AdrReproducesUniformStrainOnRollers) {
  for (const auto& mat : {kOsbSteel, kBbSteel}) {
    auto s = solve(rollers(mat, "type = \"adr\"\ntolerance = 1e-10\n"));
    EXPECT_TRUE(s.sim->summary().converged);
    const FieldError e = rollers_error(s.sim->model(), 50e6);
    EXPECT_LT(e.l2, 0.01) << mat;
    EXPECT_LT(e.max, 0.025) << mat;
    EXPECT_LT(e.away, 0.015) << mat;
  }
}

// The aligned cubic crystal is orthotropic, so rollers are compatible with
// a uniform state as well.  Its strongly direction-dependent bonds make the
// surface layers less accurate (see physics/rollers.hpp).
TEST(Statics, AlignedCubicCrystalOnRollers) {
  auto s = solve(rollers(kFe0, "type = \"cg_static\"\ntolerance = 1e-10\n", 6.0));
  EXPECT_TRUE(s.sim->summary().converged);
  const FieldError e = rollers_error(s.sim->model(), 50e6);
  EXPECT_LT(e.l2, 0.025);
  EXPECT_LT(e.away, 0.03);
}

}  // namespace
}  // namespace pdsim::test
