// The material described once (issue 17, points 1 and 2): an isotropic
// model given a cubic crystal takes its Voigt or Hill average and says so;
// bb_isotropic accepts any Poisson's ratio and warns; one override switches
// the quickstart to every model.
#include <gtest/gtest.h>

#include <algorithm>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/materials/physical_material.hpp"
#include "pdsim/scene/scene.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

bool any_warning(const Scene& s, const std::string& text) {
  return std::any_of(s.warnings().begin(), s.warnings().end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// A crystal with Zener ratio 1 is isotropic: both averages give back its E and nu.
TEST(PhysicalMaterial, AveragesOfAnIsotropicCrystalAreExact) {
  const double E = 200e9, nu = 0.3, f = E / ((1 + nu) * (1 - 2 * nu));
  for (const char* kind : {"voigt", "hill"}) {
    const IsotropicAverage a = cubic_average(f * (1 - nu), f * nu, E / (2 * (1 + nu)), kind);
    EXPECT_NEAR(a.E / E, 1.0, 1e-12) << kind;
    EXPECT_NEAR(a.nu, nu, 1e-12) << kind;
  }
}

// alpha-Fe (C11 = 231.4, C12 = 134.7, C44 = 116.4 GPa): the Hill average is
// the handbook polycrystalline iron (E about 211 GPa, nu about 0.29); Voigt
// is the stiffer upper bound.
TEST(PhysicalMaterial, HillAverageOfIronIsPolycrystallineIron) {
  const IsotropicAverage hill = cubic_average(231.4e9, 134.7e9, 116.4e9, "hill");
  const IsotropicAverage voigt = cubic_average(231.4e9, 134.7e9, 116.4e9, "voigt");
  EXPECT_NEAR(hill.E / 211e9, 1.0, 0.02);
  EXPECT_NEAR(hill.nu, 0.29, 0.01);
  EXPECT_GT(voigt.E, hill.E);
}

// --set material.type=X on the quickstart (a silicon crystal) loads for
// every model; the isotropic ones warn which average they took, and their
// model stiffness is that average's.
TEST(PhysicalMaterial, OneOverrideSwitchesTheQuickstartToEveryModel) {
  const std::string text = read_text(source_path("share/scenes/quickstart.toml"));
  for (const char* type : {"osb_cubic", "bb_cubic", "osb_isotropic", "bb_isotropic"}) {
    const std::string set = std::string("material.type=") + type;
    Scene s = scene_from_text(text, {set});
    EXPECT_EQ(s.section("material").string("type"), type);
    const bool isotropic = std::string(type).find("isotropic") != std::string::npos;
    EXPECT_EQ(any_warning(s, "Voigt-Reuss-Hill average"), isotropic) << type;
  }
  const Scene base = scene_from_text(text);
  const Params m = base.section("material");
  const IsotropicAverage hill = cubic_average(m.real("C11"), m.real("C12"), m.real("C44"), "hill");
  auto model = model_from_text(text, false, {"material.type=osb_isotropic"});
  const Plane plane = base.context().plane;
  const Stiffness want = rotate_cubic(isotropic_stiffness(hill.E, hill.nu, plane), 0.0);
  EXPECT_NEAR(model->material->stiffness(0).R11 / want.R11, 1.0, 1e-12);
  EXPECT_NEAR(model->material->stiffness(0).R12 / want.R12, 1.0, 1e-12);
  Scene voigt = scene_from_text(text, {"material.type=bb_isotropic", "material.average=voigt"});
  EXPECT_TRUE(any_warning(voigt, "Voigt average"));
}

// bb_isotropic takes any nu, keeps E, and says what it cannot represent.
TEST(PhysicalMaterial, BondBasedIsotropicAcceptsAnyPoissonRatioAndWarns) {
  const std::string text = edited(tiny_scene(), "density = 7800.0", "density = 7800.0\npoisson_ratio = 0.25");
  Scene s = scene_from_text(text);
  EXPECT_TRUE(any_warning(s, "fixes Poisson's ratio at 0.333333 in plane stress")) << s.warnings().size();
  EXPECT_TRUE(any_warning(s, "nu = 0.25 is not represented"));
  Scene exact =
      scene_from_text(edited(tiny_scene(), "density = 7800.0", "density = 7800.0\npoisson_ratio = 0.3333333333333333"));
  EXPECT_FALSE(any_warning(exact, "fixes Poisson's ratio"));
}

// An incomplete crystal is an input error naming the missing key.
TEST(PhysicalMaterial, AnIncompleteCrystalIsAnError) {
  const std::string text = edited(tiny_scene(), "youngs_modulus = 200.0e9", "C11 = 231.4e9\nC12 = 134.7e9");
  try {
    scene_from_text(text);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("material.C44"), std::string::npos) << msg;
    EXPECT_NE(msg.find("needs C11, C12 and C44"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace pdsim::test
