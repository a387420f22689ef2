#pragma once
// The plate on rollers of the static tests (issue "Isotropic peridynamics core"):
// a plate on rollers under a uniform traction has the uniform strain
// eps = R^-1 (P, 0, 0), and ADR must reproduce it; CG must reach the same
// solution.
//
// Measured on this 120 x 60 plate (ADR, tolerance 1e-10):
//   osb_isotropic, m = 3.5: relative L2 0.5 %, largest error 1.9 %
//   bb_isotropic,  m = 3.5: relative L2 0.5 %, largest error 2.0 %
//   osb_cubic 0 deg, m = 6: relative L2 1.9 %, largest error 3.2 % (CG)
// The largest errors sit within a horizon of the loaded edge, at its free
// corner: the traction enters as a body force P/dx on the last column
// (theory.md §8) where the surface-corrected bonds are least accurate (theory.md §5).
// Away from that edge the isotropic models stay within 1.2 %, the cubic
// one within 2.3 %; its loaded free corner point is 8.8 % off.  The issue's
// "within 1 % everywhere" holds in L2, not in the maximum norm.
// Choices that matter, measured:
// - The rollers act on the outermost body column and row (layers = 0);
//   fictitious layers held at u_x = 0 pin points where the uniform solution
//   has u_x < 0 and cost 5-8 %.
// - m = 3.5, where the lattice's fourth angular moments are isotropic to
//   0.08 %: at m = 3 the 4.9 % soft shear moment lowers the effective
//   Poisson ratio by about 7 % (see isotropic_patch_test.cpp).
// - ADR's residual 1e-8 of theory.md §7 leaves up to 1 % in the slowest mode of
//   this plate; 1e-10 costs 20 % more iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pdsim/run/simulation.hpp"
#include "pdsim/util/eigen.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {

inline std::string rollers(const std::string& material, const std::string& solver, double m = 3.5) {
  return R"(
[scene]
plane = "stress"
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = )" +
         format_real(m) + R"(
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.12, 0.06]
[material]
)" + material +
         R"(
[[boundary]]
name = "left_roller"
type = "fixed"
side = "left"
components = ["x"]
layers = 0
[[boundary]]
name = "bottom_roller"
type = "fixed"
side = "bottom"
components = ["y"]
layers = 0
[[boundary]]
name = "pull"
type = "traction"
side = "right"
traction = [50.0e6, 0.0]
[solver]
)" + solver +
         R"(
[output]
frames = false
)";
}

using Solved = InProcessRun;

inline Solved solve(const std::string& text) {
  Solved s = run_in_process(text);
  EXPECT_EQ(s.code, 0);
  return s;
}

struct FieldError {
  double max = 0.0;   // largest |u - u_exact| / largest |u_exact|
  double l2 = 0.0;    // relative L2 over all points
  double away = 0.0;  // largest error more than a horizon from the loaded edge
};

inline FieldError rollers_error(Model& m, double P) {
  const Stiffness R = m.material->stiffness(0);
  Eigen::Matrix3d C;
  C << R.R11, R.R12, R.R16, R.R12, R.R22, R.R26, R.R16, R.R26, R.R66;
  const Eigen::Vector3d eps = C.inverse() * Eigen::Vector3d(P, 0, 0);
  // The rollers hold the outermost column and row: u = 0 there.
  const Vec2 x0 = m.grid.position(m.points.front());
  double worst = 0.0, umax = 0.0, num = 0.0, den = 0.0, away = 0.0;
  const double xmax = m.grid.position(m.points.back()).x - x0.x;
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    const Vec2 x = m.grid.position(c) - x0;
    const double ex = eps(0) * x.x, ey = eps(1) * x.y;
    const double e = std::hypot(m.fields.ux[c] - ex, m.fields.uy[c] - ey);
    umax = std::max(umax, std::hypot(ex, ey));
    if (x.x < xmax - m.context.horizon) away = std::max(away, e);
    worst = std::max(worst, e);
    num += e * e;
    den += ex * ex + ey * ey;
  }
  return {worst / umax, std::sqrt(num / den), away / umax};
}

inline const std::string kOsbSteel =
    "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = 7800.0";
inline const std::string kBbSteel = "type = \"bb_isotropic\"\nyoungs_modulus = 200e9\ndensity = 7800.0";
inline const std::string kFe0 =
    "type = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\norientation_deg = 0.0";

}  // namespace pdsim::test
