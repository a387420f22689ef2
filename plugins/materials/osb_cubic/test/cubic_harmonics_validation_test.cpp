// Copper on the s41 plate (issue 20, theory.md §3.2): osb_cubic with the
// cubic harmonic cos(8 psi) that copper needs (A = 3.21), the moment
// correction, cg_static, 200 x 100, m = 6, against the built-in FEM with
// copper's physical stiffness (what osb_cubic's stiffness() returns, the
// harmonics having no fourth moment).  The bound is the 0.5 %; an
// independent linearised reference puts copper at 0.30 % (0 deg) and
// 0.37 % (30 deg) from CalculiX, and the built-in FEM matches CalculiX on
// s41 to a few 0.01 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

class S41Copper : public ::testing::TestWithParam<double> {};

TEST_P(S41Copper, AgainstBuiltInFemWithinHalfAPercent) {
  const double gamma = GetParam();
  const CompareOutcome out =
      compare_in_process("share/scenes/paper/s41_fe_single_static.toml",
                         {"material.C11=168.4e9", "material.C12=121.4e9", "material.C44=75.4e9",
                          "material.density=8960.0", "material.orientation_deg=" + format_real(gamma),
                          "corrections.surface=moment", "solver.type=cg_static", "solver.tolerance=1e-10"},
                         "s41-copper");
  ASSERT_TRUE(out.compared);
  std::printf("[ harmonics] s41 copper, gamma %g deg, 200 x 100, m = 6: PD against the built-in FEM %.4f %%\n", gamma,
              100.0 * out.report.field.rel_l2);
  EXPECT_LT(out.report.field.rel_l2, 0.005);
}

INSTANTIATE_TEST_SUITE_P(S41, S41Copper, ::testing::Values(0.0, 30.0),
                         [](const auto& info) { return "gamma" + std::to_string(static_cast<int>(info.param)); });

}  // namespace
}  // namespace pdsim::test
