// Higher cubic harmonics in osb_cubic's bond constant (issue 20, theory.md
// §3.2): the linear programme against closed forms and an independent 1-D
// search, the number of terms chosen per crystal, the stiffness unchanged,
// b positive in every direction, and the refusals.
//
// Crystals (GPa; A = 2 C44 / (C11 - C12) is checked in ZenerRatios):
//   alpha-Fe 231.4 / 134.7 / 116.4 (the paper), A = 2.41
//   Si       165.6 /  63.9 /  79.5 (the paper), A = 1.56
//   Cu       168.4 / 121.4 /  75.4 (the issue),  A = 3.21
//   Pb        49.5 /  42.3 /  14.9 (Kittel, Introduction to Solid State
//             Physics, table of cubic elastic constants), A = 4.14
//   Na         7.59 /  6.33 /  4.20 (low-temperature ultrasonic values,
//             Diederich and Trivisonno 1966), A = 6.67
//   "A20"    200 / 100 / 1000, an invented crystal with A = 20
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "pdsim/core/errors.hpp"
#include "pdsim/materials/bond_model.hpp"
#include "pdsim/materials/cubic_harmonics.hpp"
#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/util/format.hpp"
#include "pdsim/util/max_min_lp.hpp"
#include "physics/patch_helpers.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

struct Crystal {
  const char* name;
  double C11, C12, C44;  // GPa
};
const Crystal kFe{"Fe", 231.4, 134.7, 116.4}, kSi{"Si", 165.6, 63.9, 79.5}, kCu{"Cu", 168.4, 121.4, 75.4},
    kPb{"Pb", 49.5, 42.3, 14.9}, kNa{"Na", 7.59, 6.33, 4.20}, kA20{"A20", 200.0, 100.0, 1000.0};

std::string crystal_keys(const Crystal& c, const std::string& harmonics = "auto") {
  return "C11 = " + format_real(c.C11 * 1e9) + "\nC12 = " + format_real(c.C12 * 1e9) +
         "\nC44 = " + format_real(c.C44 * 1e9) + "\ndensity = 8000.0\nfracture_toughness = 1.0e6\nharmonics = \"" +
         harmonics + "\"\n";
}

// A 12 x 12 plate at m = 3 with the moment correction.
std::string crystal_plate(const Crystal& c, double gamma_deg, const std::string& plane = "stress",
                          const std::string& harmonics = "auto", const std::string& surface = "moment") {
  return "[scene]\nplane = \"" + plane +
         "\"\nthickness = 1.0e-4\n[lattice]\nspacing = 1.0e-4\nhorizon_factor = 3.0\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [1.2e-3, 1.2e-3]\n[material]\ntype = \"osb_cubic\"\n" +
         crystal_keys(c, harmonics) + "orientation_deg = " + format_real(gamma_deg) + "\n[corrections]\nsurface = \"" +
         surface + "\"\n[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
}

std::map<std::string, double> figures(const Model& m) {
  std::map<std::string, double> f;
  for (const auto& [k, v] : m.figures) f[k] = v;
  return f;
}

double state_a(const Material& m) {
  return dynamic_cast<const StateBasedMaterial&>(m).a();
}

// Bond constant with every energy term uncorrected.
double uncorrected_b(const Material& m, double phi) {
  const double ones[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  return m.bond_constant(phi, 0.0 /* osb_cubic: no length dependence */, 0, 0, ones);
}

std::string refusal(const std::string& toml) {
  try {
    scene_from_text(toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CubicHarmonics, ZenerRatios) {
  const std::pair<Crystal, double> expected[] = {{kCu, 3.21}, {kPb, 4.14}, {kNa, 6.67}, {kA20, 20.0}};
  for (const auto& [c, A] : expected) EXPECT_NEAR(zener_ratio(c.C11, c.C12, c.C44), A, 0.005) << c.name;
}

// Closed forms: with base cos(8 psi) the best coefficient of cos(8 psi) is
// -1 (a flat 0; any other c leaves (1 + c) cos(8 psi), whose minimum is
// -|1 + c|); with base 1 + 0.3 cos(8 psi) - 0.2 cos(12 psi) it is the flat 1.
TEST(MaxMinLp, ClosedForms) {
  constexpr int N = 180;
  std::vector<double> base1(N + 1), base2(N + 1);
  std::vector<std::vector<double>> cols(2, std::vector<double>(N + 1));
  for (int i = 0; i <= N; ++i) {
    const double psi = 0.25 * std::numbers::pi * i / N;
    cols[0][i] = std::cos(8 * psi);
    cols[1][i] = std::cos(12 * psi);
    base1[i] = cols[0][i];
    base2[i] = 1.0 + 0.3 * cols[0][i] - 0.2 * cols[1][i];
  }
  const MaxMinResult r1 = maximise_minimum(base1, {cols[0]});
  ASSERT_TRUE(r1.bounded);
  EXPECT_NEAR(r1.coefficients[0], -1.0, 1e-12);  // rounding of a few pivots
  EXPECT_NEAR(r1.minimum, 0.0, 1e-12);
  const MaxMinResult r2 = maximise_minimum(base2, cols);
  ASSERT_TRUE(r2.bounded);
  EXPECT_NEAR(r2.coefficients[0], -0.3, 1e-12);
  EXPECT_NEAR(r2.coefficients[1], 0.2, 1e-12);
  EXPECT_NEAR(r2.minimum, 1.0, 1e-12);
}

// With one harmonic, min_i (b_i + c cos(8 psi_i)) is concave in c: a ternary
// search over c (no LP) finds the same optimum.  Copper, plane stress.
TEST(MaxMinLp, OneHarmonicAgreesWithTernarySearch) {
  const ReducedStiffness q = cubic_stiffness(168.4e9, 121.4e9, 75.4e9, Plane::Stress);
  const double b1 = 3 * (3 * (q.Q11 - q.Q12) - 2 * q.Q66), b2 = 48 * (2 * q.Q66 - (q.Q11 - q.Q12));  // x 2 pi h delta^4
  ASSERT_LT(b1, 0.0);
  const CubicBondShape s = fit_cubic_harmonics(b1, b2, 2);
  auto min_over_psi = [&](double c) {
    double low = 1e300;
    for (int i = 0; i <= 1440; ++i) {
      const double psi = 0.25 * std::numbers::pi * i / 1440;
      low = std::min(low, b1 + b2 * cubic_factor(psi) + c * std::cos(8 * psi));
    }
    return low;
  };
  double lo = -10 * std::abs(b2), hi = 10 * std::abs(b2);
  for (int it = 0; it < 200; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (min_over_psi(m1) < min_over_psi(m2)) {
      lo = m1;
    } else {
      hi = m2;
    }
  }
  const double mean = b1 + b2 / 8;
  // The LP samples every 0.25 deg, the search every 1/32 deg: the optimal
  // minima differ by the curvature of b over a quarter degree, below 1e-4
  // mean b.  (The coefficient itself is not unique to that level: near the
  // optimum the active minimum sits close to a zero of cos(8 psi).)
  EXPECT_NEAR(s.minimum() / mean, min_over_psi(lo) / mean, 1e-4);
}

// "auto" takes the fewest terms with min b >= 0.1 mean b: K = 1 for Fe and Si
// (the paper's form, two energy terms), more for the others; the term
// before the chosen one does not reach 0.1.  Printed: the coefficients.
TEST(CubicHarmonics, FewestTermsPerCrystal) {
  // Na: K = 3 gives 0.086 < 0.1; A = 20: no K <= 8 reaches 0.1, K = 6 is
  // the first with b > 0 (K = 5 leaves min b < 0).
  const std::pair<Crystal, int> expected[] = {{kFe, 1}, {kSi, 1}, {kCu, 2}, {kPb, 2}, {kNa, 4}, {kA20, 6}};
  for (const char* plane : {"stress", "strain"}) {
    for (const auto& [c, K] : expected) {
      auto m = model_from_text(crystal_plate(c, 0.0, plane));
      auto f = figures(*m);
      std::printf("[ harmonics] %s plane %s: K = %g", c.name, plane, f["harmonics_K"]);
      for (int k = 2; k <= f["harmonics_K"]; ++k) {
        std::printf(", c%d / mean b = %.4f", 4 * k, f["harmonics_c" + std::to_string(4 * k) + "_over_mean_b"]);
      }
      std::printf(", min b / mean b = %.4f\n", f["min_b_over_mean_b"]);
      if (std::string(plane) == "stress") {
        EXPECT_EQ(f["harmonics_K"], K) << c.name;
      }
      const bool weak = c.name == std::string("A20");
      EXPECT_GE(f["min_b_over_mean_b"], weak ? 0.0 : kHarmonicsMinOverMean) << c.name;
      EXPECT_EQ(m->material->energy_terms().size(), f["harmonics_K"] > 1 ? 3u : 2u) << c.name;
      std::size_t warned = 0;
      for (const auto& w : m->warnings)
        warned += w.find("cubic harmonics to keep b(psi) positive") != std::string::npos;
      EXPECT_EQ(warned, weak ? 1u : 0u) << c.name << ": a warning where min b < 0.1 mean b";
      const int fewer = static_cast<int>(f["harmonics_K"]) - 1;
      if (fewer >= 2) {
        // One term fewer is not enough: below 0.1 (not positive for A = 20).
        const std::string toml = crystal_plate(c, 0.0, plane, std::to_string(fewer));
        if (weak) {
          EXPECT_NE(refusal(toml).find("still not positive"), std::string::npos) << c.name;
        } else {
          EXPECT_LT(figures(*model_from_text(toml))["min_b_over_mean_b"], kHarmonicsMinOverMean) << c.name;
        }
      } else if (fewer == 1) {
        // The paper's form, in closed form: min(b1, b1 + b2/4) / (b1 + b2/8)
        // from the reduced stiffness (theory.md §3.2).
        const ReducedStiffness q =
            cubic_stiffness(c.C11, c.C12, c.C44, std::string(plane) == "stress" ? Plane::Stress : Plane::Strain);
        const double b1 = 3 * (3 * (q.Q11 - q.Q12) - 2 * q.Q66), b2 = 48 * (2 * q.Q66 - (q.Q11 - q.Q12));
        EXPECT_LT(std::min(b1, b1 + b2 / 4) / (b1 + b2 / 8), kHarmonicsMinOverMean) << c.name;
      }
    }
  }
}

// b(phi) > 0 in every direction, sampled every 0.05 deg over the full circle
// (independent of the LP's and the shape's own grids), at 0, 22.5 and 30 deg.
TEST(CubicHarmonics, BondConstantPositiveInEveryDirection) {
  for (const Crystal& c : {kCu, kPb, kNa, kA20}) {
    for (const char* plane : {"stress", "strain"}) {
      for (double g : {0.0, 22.5, 30.0}) {
        auto m = model_from_text(crystal_plate(c, g, plane));
        double low = 1e300, mean = 0.0;
        constexpr int kPoints = 7200;
        for (int i = 0; i < kPoints; ++i) {
          const double b = uncorrected_b(*m->material, 2 * std::numbers::pi * i / kPoints);
          low = std::min(low, b);
          mean += b / kPoints;
        }
        EXPECT_GT(low, 0.0) << c.name << " " << plane << " " << g;
        // 0.1 mean b (0.02 for A = 20, which no K <= 8 brings to 0.1), less
        // what the finer sampling may find between the shape's samples.
        EXPECT_GT(low / mean, c.name == std::string("A20") ? 0.019 : 0.099) << c.name << " " << plane << " " << g;
      }
    }
  }
}

// The bulk continuum energy with the harmonics on equals 1/2 eps . R . eps
// for five homogeneous strains at 0, 22.5 and 30 deg, plane stress and
// strain: cos(4 k psi), k >= 2, has no fourth moment.  1e-12: the 1440-point
// trapezoid rule is exact for these trigonometric polynomials, and what is
// left is rounding of the sum (the harmonic part of b is up to ~10 times the
// mean for A = 20, cancelling to 1e-15 relative per term).  R is the
// physical crystal's, computed independently of the model.
TEST(CubicHarmonics, StiffnessUnchanged) {
  for (const Crystal& c : {kFe, kCu, kPb, kNa}) {
    for (const char* plane : {"stress", "strain"}) {
      const Plane p = std::string(plane) == "stress" ? Plane::Stress : Plane::Strain;
      const ReducedStiffness q = cubic_stiffness(c.C11 * 1e9, c.C12 * 1e9, c.C44 * 1e9, p);
      for (double g : {0.0, 22.5, 30.0}) {
        auto m = model_from_text(crystal_plate(c, g, plane));
        const Stiffness R = rotate_cubic(q, g * std::numbers::pi / 180.0);
        for (const auto& e : patch_strains(1e-3)) {
          const double w =
              continuum_pd_energy(*m->material, e, m->context.thickness, m->context.horizon, state_a(*m->material));
          EXPECT_NEAR(w / continuum_energy(R, e), 1.0, 1e-12) << c.name << " " << plane << " " << g;
        }
      }
    }
  }
}

// The harmonics term alone (G = (0, 0, 1)) has zero second and fourth
// moments, so the moment correction's targets are those of the paper's two
// terms: its continuum energy is rounding next to the whole.
TEST(CubicHarmonics, HarmonicsTermHasNoEnergyForAnyStrain) {
  for (const Crystal& c : {kCu, kNa}) {
    auto m = model_from_text(crystal_plate(c, 30.0));
    ASSERT_EQ(m->material->energy_terms().size(), 3u);
    const double only[3] = {0, 0, 1};
    for (const auto& e : patch_strains(1e-3)) {
      double part = 0.0, whole = 0.0;
      for (int i = 0; i < 1440; ++i) {
        const double phi = 2 * std::numbers::pi * i / 1440;
        const double s = e.e11 * std::pow(std::cos(phi), 2) + e.e22 * std::pow(std::sin(phi), 2) +
                         e.g12 * std::cos(phi) * std::sin(phi);
        part += m->material->bond_constant(phi, 0.0, 0, 0, only) * s * s;
        whole += uncorrected_b(*m->material, phi) * s * s;
      }
      EXPECT_LT(std::abs(part / whole), 1e-13) << c.name;
    }
  }
}

TEST(CubicHarmonics, OffRefusesCopperAndSuggestsAuto) {
  const std::string msg = refusal(crystal_plate(kCu, 0.0, "stress", "off"));
  EXPECT_NE(msg.find("3.209"), std::string::npos) << msg;
  EXPECT_NE(msg.find("b(0) = b1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("harmonics = \"auto\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.toml:"), std::string::npos) << msg;
  // The paper's form is what "off" and "1" mean: Fe runs with both.
  EXPECT_NO_THROW(model_from_text(crystal_plate(kFe, 0.0, "stress", "off")));
}

TEST(CubicHarmonics, EnergyMethodRefusedWithHarmonics) {
  const std::string msg = refusal(crystal_plate(kCu, 0.0, "stress", "auto", "energy"));
  EXPECT_NE(msg.find("\"moment\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("no fourth moment"), std::string::npos) << msg;
  EXPECT_NE(msg.find("harmonics"), std::string::npos) << msg;
  // Fe needs none, so the paper's energy method stays available to it.
  EXPECT_NO_THROW(model_from_text(crystal_plate(kFe, 0.0, "stress", "auto", "energy")));
}

// The command line: exit 2 with the message, for the example scene with the
// energy method and with the paper's form.
TEST(CubicHarmonics, CommandLineRefusalsExitTwo) {
  const std::string scene = source_path("share/scenes/examples/cu_notch.toml");
  const CommandResult energy = run_pdsim({"check", scene, "--set", "corrections.surface=energy"});
  EXPECT_EQ(energy.exit_code, 2) << energy.output;
  EXPECT_NE(energy.output.find("cu_notch.toml:"), std::string::npos) << energy.output;
  EXPECT_NE(energy.output.find("surface = \"moment\""), std::string::npos) << energy.output;
  const CommandResult off = run_pdsim({"check", scene, "--set", "material.harmonics=off"});
  EXPECT_EQ(off.exit_code, 2) << off.output;
  EXPECT_NE(off.output.find("harmonics = \"auto\""), std::string::npos) << off.output;
  EXPECT_EQ(run_pdsim({"check", scene}).exit_code, 0);
}

TEST(CubicHarmonics, MoreThanEightTermsRefused) {
  for (const char* bad : {"9", "0", "12"}) {
    const std::string msg = refusal(crystal_plate(kCu, 0.0, "stress", bad));
    EXPECT_NE(msg.find("K must be 1 to 8"), std::string::npos) << msg;
    EXPECT_NE(msg.find("harmonics"), std::string::npos) << msg;
  }
  EXPECT_NE(refusal(crystal_plate(kCu, 0.0, "stress", "many")).find("is not \"auto\""), std::string::npos);
  // A crystal that eight terms cannot make positive: A = 50.
  const Crystal extreme{"A50", 200.0, 100.0, 2500.0};
  const std::string msg = refusal(crystal_plate(extreme, 0.0));
  EXPECT_NE(msg.find("K is capped at 8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("min b / mean b"), std::string::npos) << msg;
}

// The bond-based baseline has no harmonics: its refusal says so.
TEST(CubicHarmonics, BondBasedRefusalSaysItHasNoSuchFreedom) {
  // 3 Q12 < Q11: a crystal with a small C12 at 45 deg (Type-2 bonds exist).
  const std::string toml =
      "[scene]\nthickness = 1.0e-4\n[lattice]\nspacing = 1.0e-4\nhorizon_factor = 3.0\n[body]\nshape = \"rectangle\"\n"
      "min = [0.0, 0.0]\nmax = [1.2e-3, 1.2e-3]\n[material]\ntype = \"bb_cubic\"\nC11 = 200e9\nC12 = 20e9\nC44 = 50e9\n"
      "density = 8000.0\norientation_deg = 0.0\n[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
  const std::string msg = refusal(toml);
  EXPECT_NE(msg.find("no such freedom"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fixes c2"), std::string::npos) << msg;
}

}  // namespace
}  // namespace pdsim::test
