// cg_static (theory.md §7): on the plate on rollers it reaches ADR's
// solution in fewer iterations, and it refuses a scene with damage, which
// its linearisation cannot represent.
#include <gtest/gtest.h>

#include <cmath>

#include "pdsim/core/errors.hpp"
#include "physics/rollers.hpp"

namespace pdsim::test {
namespace {

TEST(Statics, ConjugateGradientsReachTheAdrSolution) {
  auto adr = solve(rollers(kOsbSteel, "type = \"adr\"\ntolerance = 1e-10\n"));
  auto cg = solve(rollers(kOsbSteel, "type = \"cg_static\"\ntolerance = 1e-10\n"));
  ASSERT_TRUE(adr.sim->summary().converged && cg.sim->summary().converged);
  Model& a = adr.sim->model();
  Model& b = cg.sim->model();
  double diff = 0.0, umax = 0.0;
  for (auto c : a.points) {
    diff = std::max(diff, std::hypot(a.fields.ux[c] - b.fields.ux[c], a.fields.uy[c] - b.fields.uy[c]));
    umax = std::max(umax, std::hypot(a.fields.ux[c], a.fields.uy[c]));
  }
  // ADR solves the geometrically nonlinear problem, CG its linearisation:
  // they differ at the order of the strain (2.5e-4 here).
  EXPECT_LT(diff / umax, 1e-3);
  EXPECT_LT(cg.sim->summary().iterations, adr.sim->summary().iterations);
}

TEST(Statics, ConjugateGradientsRefuseDamage) {
  std::string text = rollers(kOsbSteel, "type = \"cg_static\"\n");
  text += "[damage]\ntype = \"critical_stretch\"\ncritical_stretch = 0.01\n";
  const Scene scene = scene_from_text(text);
  RunOptions o;
  o.quiet = true;
  o.write_outputs = false;
  Simulation sim(scene, plugins(), o);
  try {
    sim.run();
    FAIL() << "cg_static ran a damage scene";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run a scene with [damage]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pdsim::test
