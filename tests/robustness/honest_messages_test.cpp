// Messages that match the input (issue 18, item 8):
// - C11 = 1e200 (with C12, C44 to scale) overflows C12^2 / C11 and was
//   reported as a Zener ratio of 1.2 "3 or more" with b1 = -nan;
// - A = 2.8 in plane stress was refused with the advice "use a crystal with
//   1/3 < A < 3", which it meets: the limit of eq. 26 is in the reduced
//   stiffnesses, and the message now states it with the crystal's values;
// - orientation_deg = 1e308 gave "bond constant -nan": beyond +-1e6 deg is
//   refused, and an angle and its equivalent (+ k 360) give identical runs.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/util/format.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

// A 2 x 1 mm alpha-Fe-like crystal with damage, plane stress.
std::string crystal(double C11, double C12, double C44, const std::string& extra = "") {
  const std::string constants =
      "C11 = " + format_real(C11) + "\nC12 = " + format_real(C12) + "\nC44 = " + format_real(C44) + "\n";
  return "[scene]\nthickness = 1.0e-4\n[lattice]\nspacing = 1.0e-4\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [2.0e-3, 1.0e-3]\n"
         "[material]\ntype = \"osb_cubic\"\n" +
         constants + "density = 7870.0\nfracture_toughness = 58.4e6\n" + extra +
         "[damage]\ntype = \"critical_stretch\"\n"
         "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-1.0, 0.0]\n"
         "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [1.0, 0.0]\n"
         "[solver]\ntype = \"velocity_verlet\"\nsteps = 20\n[output]\nframes = false\npicture = false\n";
}

std::string refusal(const std::string& text) {
  return input_error_of([&] { scene_from_text(text); });
}

TEST(HonestMessages, OverflowingStiffnessesAreNamed) {
  const std::string text = crystal(1e200, 5.8e199, 5.0e199);
  const std::string msg = refusal(text);
  EXPECT_CONTAINS(msg, position_of(text, format_real(1e200)) + ": key 'material.C11'");
  EXPECT_CONTAINS(msg, "overflows");
  EXPECT_NOT_CONTAINS(msg, "nan");
  EXPECT_NOT_CONTAINS(msg, "Zener");
}

// With the paper's form of b(psi) (harmonics = "off"); the default "auto"
// adds cubic harmonics to such a crystal (min b / mean b < 0.1), which
// raises the smallest b and so the denominator: it then runs.
TEST(HonestMessages, ThePlaneStressLimitOfEquation26IsStatedWithTheCrystalsValues) {
  // A = 2 C44 / (C11 - C12) = 2.8 and 2.9, inside 1/3 < A < 3.
  for (const double A : {2.8, 2.9}) {
    SCOPED_TRACE(A);
    const double C11 = 231.4e9, C12 = 134.7e9, C44 = 0.5 * A * (C11 - C12);
    EXPECT_NO_THROW(scene_from_text(crystal(C11, C12, C44)));
    const std::string msg = refusal(crystal(C11, C12, C44, "harmonics = \"off\"\n"));
    EXPECT_CONTAINS(msg, "plane-stress reduced stiffnesses");
    EXPECT_CONTAINS(msg, "Q12 = ");
    EXPECT_CONTAINS(msg, "A = " + format_sig(A, 4));
    EXPECT_CONTAINS(msg, "16 (Q66 - Q12) / (9 pi^2)");
    EXPECT_NOT_CONTAINS(msg, "use a crystal with 1/3 < A < 3");
    // In plane strain the same crystal is fine: the limit is not A's.
    EXPECT_NO_THROW(scene_from_text(
        edited(crystal(C11, C12, C44, "harmonics = \"off\"\n"), "[scene]\n", "[scene]\nplane = \"strain\"\n")));
  }
}

TEST(HonestMessages, OrientationsBeyondAMillionDegreesAreRefused) {
  for (const char* v : {"1e308", "-1.0e7", "1e17"}) {
    SCOPED_TRACE(v);
    const std::string text = crystal(231.4e9, 134.7e9, 116.4e9, std::string("orientation_deg = ") + v + "\n");
    const std::string msg = refusal(text);
    EXPECT_CONTAINS(msg, position_of(text, v) + ": key 'material.orientation_deg'");
    EXPECT_CONTAINS(msg, "+-1e6 deg");
  }
}

TEST(HonestMessages, AnAngleAndItsEquivalentGiveIdenticalRuns) {
  const std::string base = crystal(231.4e9, 134.7e9, 116.4e9);
  const auto a = run_in_process(edited(base, "density", "orientation_deg = 30.0\ndensity"), {}, 1);
  const auto b = run_in_process(edited(base, "density", "orientation_deg = 720030.0\ndensity"), {}, 1);
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  const Model& ma = a.model();
  const Model& mb = b.model();
  ASSERT_EQ(ma.points, mb.points);
  for (auto c : ma.points) {
    ASSERT_EQ(ma.fields.ux[c], mb.fields.ux[c]);
    ASSERT_EQ(ma.fields.uy[c], mb.fields.uy[c]);
  }
  EXPECT_EQ(mb.orientation_deg, ma.orientation_deg);
}

}  // namespace
}  // namespace pdsim::test
