// The checks of theory.md §3.2 for osb_cubic: a positive definite crystal, a
// bond constant positive in every direction (the paper's form where it is,
// cubic harmonics where it is not), the energy method only with the paper's
// form, and with damage a positive denominator of eq. 26.
#include "osb_cubic_shape.hpp"

#include <cmath>
#include <numbers>

#include "pdsim/materials/finite_constants.hpp"
#include "pdsim/params/schema.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

constexpr int kAuto = 0;

// "auto" -> kAuto, "off" -> 1, "1".."8" -> K; -1 after an error.
int harmonics_setting(const Params& p, Diagnostics& diag) {
  const std::string v = p.has("harmonics") ? p.string("harmonics") : "auto";
  if (v == "auto") return kAuto;
  if (v == "off") return 1;
  if (v.size() <= 2 && !v.empty() && v.find_first_not_of("0123456789") == std::string::npos) {
    const int K = std::stoi(v);
    if (K >= 1 && K <= kMaxCubicHarmonics) return K;
    p.error(diag, "harmonics",
            "harmonics = \"" + v + "\": K must be 1 to " + std::to_string(kMaxCubicHarmonics) + ". The last term cos(" +
                std::to_string(4 * kMaxCubicHarmonics) +
                " psi) already turns every 11.25 deg, finer than the directions a horizon of a few lattice "
                "spacings resolves, and a crystal that needs more is outside what osb_cubic models (theory.md §3.2)");
    return -1;
  }
  p.error(diag, "harmonics",
          "harmonics = \"" + v + "\" is not \"auto\", \"off\" or a number of terms \"1\" to \"" +
              std::to_string(kMaxCubicHarmonics) + "\"");
  return -1;
}

const char* kOtherCrystals =
    "use a crystal with 1/3 < A < 3 (alpha-Fe has A = 2.41, Si 1.56), or model it as isotropic with "
    "osb_isotropic and averaged constants.";

// The paper's form (K = 1) refused where b is not positive along the cube
// axes (A >= 3) or the diagonals (A <= 1/3).
bool paper_form_positive(const Params& p, const CubicCrystal& crystal, const CubicBondShape& s, Diagnostics& diag) {
  const double A = crystal.zener(), b0 = s.b1, b45 = s.b1 + 0.25 * s.b2;
  const std::string what =
      "What you can do: set harmonics = \"auto\" (the default), which adds cubic harmonics "
      "cos(8 psi), ... to b(psi) and leaves the stiffness unchanged, or " +
      std::string(kOtherCrystals);
  if (!(b0 > 0.0)) {
    p.error(diag, "C44",
            "osb_cubic's paper form (harmonics = \"" + (p.has("harmonics") ? p.string("harmonics") : "off") +
                "\") cannot represent this crystal: its Zener ratio A = 2 C44 / (C11 - C12) = " + format_sig(A, 4) +
                " is 3 or more, so the bond constant along the cube axes b(0) = b1 = " + format_sig(b0, 4) +
                " is not positive (theory.md §3.2). Bonds along [100] would soften under tension and the critical "
                "stretch of eq. 26 would have no real value. " +
                what);
    return false;
  }
  if (!(b45 > 0.0)) {
    p.error(diag, "C44",
            "osb_cubic's paper form cannot represent this crystal: its Zener ratio A = " + format_sig(A, 4) +
                " is 1/3 or less, so the bond constant along the diagonals b(45 deg) = b1 + b2/4 = " +
                format_sig(b45, 4) + " is not positive (theory.md §3.2). " + what);
    return false;
  }
  return true;
}

bool harmonics_positive(const Params& p, const CubicCrystal& crystal, const CubicBondShape& s, bool automatic,
                        Diagnostics& diag) {
  const double ratio = s.minimum() / s.mean();
  if (automatic && !(s.minimum() > 0.0)) {
    p.error(diag, "C44",
            "osb_cubic cannot represent this crystal (Zener ratio A = " + format_sig(crystal.zener(), 4) +
                "): even K = " + std::to_string(kMaxCubicHarmonics) + " cubic harmonics leave min b / mean b = " +
                format_sig(ratio, 3) + ", not positive, and K is capped at " + std::to_string(kMaxCubicHarmonics) +
                " (finer harmonics than cos(32 psi) are not resolved by a family of a few lattice spacings; "
                "theory.md §3.2). What you can do: " +
                kOtherCrystals);
    return false;
  }
  if (!(s.minimum() > 0.0)) {
    p.error(diag, "harmonics",
            "with K = " + std::to_string(s.K) +
                " cubic harmonics the bond constant of this crystal (A = " + format_sig(crystal.zener(), 4) +
                ") is still not positive in every direction: min b / mean b = " + format_sig(ratio, 3) +
                " (theory.md §3.2). Use a larger K or harmonics = \"auto\".");
    return false;
  }
  return true;
}

}  // namespace

OsbCubicConstants osb_cubic_constants(const ReducedStiffness& q, double h, double delta) {
  const double pi = std::numbers::pi, d4 = std::pow(delta, 4);
  return {0.5 * (q.Q12 - q.Q66), 3.0 * (3.0 * (q.Q11 - q.Q12) - 2.0 * q.Q66) / (2.0 * pi * h * d4),
          24.0 * (2.0 * q.Q66 - (q.Q11 - q.Q12)) / (pi * h * d4), 2.0 / (pi * h * std::pow(delta, 3))};
}

CubicBondShape osb_cubic_shape(const Params& p, const SceneContext& scene, Diagnostics& diag) {
  CubicBondShape paper;
  const double C11 = p.real("C11"), C12 = p.real("C12");
  if (!(C11 > std::abs(C12) && C11 + 2.0 * C12 > 0.0)) {
    p.error(diag, "C12", "the cubic stiffness is not positive definite (need C11 > |C12| and C11 + 2 C12 > 0)");
    return paper;
  }
  const int setting = harmonics_setting(p, diag);
  if (setting < 0) return paper;
  const CubicCrystal crystal = CubicCrystal::from(p, scene);
  const OsbCubicConstants k = osb_cubic_constants(crystal.Q, scene.thickness, scene.horizon);
  paper.b1 = k.b1;
  paper.b2 = k.b2;
  if (!check_finite_constants(p, {"C11", "C12", "C44"},
                              {{"Q11", crystal.Q.Q11},
                               {"Q12", crystal.Q.Q12},
                               {"Q66", crystal.Q.Q66},
                               {"A", crystal.zener()},
                               {"a", k.a},
                               {"b1", k.b1},
                               {"b2", k.b2},
                               {"b(45 deg)", k.b1 + 0.25 * k.b2}},
                              diag)) {
    return paper;
  }
  const CubicBondShape s =
      setting == kAuto ? choose_cubic_harmonics(k.b1, k.b2) : fit_cubic_harmonics(k.b1, k.b2, setting);
  if (s.K == 1 ? !paper_form_positive(p, crystal, s, diag) : !harmonics_positive(p, crystal, s, setting == kAuto, diag))
    return paper;
  if (s.K > 1 && scene.surface_correction == "energy") {
    p.error(diag, "harmonics",
            "this crystal (A = " + format_sig(crystal.zener(), 4) + ") needs K = " + std::to_string(s.K) +
                " cubic harmonics, and [corrections] surface = \"energy\" cannot correct them: the energy method "
                "(theory.md §5.1) has one factor per part of the energy from its energy under two uniaxial "
                "strains, and cos(8 psi), ... have none (no fourth moment), so their factor is 0/0. Use "
                "surface = \"moment\" (theory.md §5.2), which corrects the whole b(psi), or \"none\".");
    return paper;
  }
  if (scene.damage_enabled) {
    // s0^2 = Gc / (delta [b(psi) h delta^4 + 32 a / (9 pi^2)]), at the
    // smallest b(psi).  The limit is in the reduced stiffnesses, not in A
    // alone: with the paper's form, b(psi) h delta^4 + 32 a / (9 pi^2) > 0
    // reads
    //   3 [3 (Q11 - Q12) - 2 Q66] / (2 pi) + 16 (Q12 - Q66) / (9 pi^2) > 0   (psi = 0)
    //   3 [6 Q66 - (Q11 - Q12)] / (2 pi) + 16 (Q12 - Q66) / (9 pi^2) > 0     (psi = 45 deg)
    // so a large C44 against C12 (a < 0) fails well inside 1/3 < A < 3.
    const double h = scene.thickness, d4 = std::pow(scene.horizon, 4);
    const double extra = 32.0 * k.a / (9.0 * std::numbers::pi * std::numbers::pi);
    const double low = s.minimum() * h * d4 + extra;
    if (!(low > 0.0)) {
      const bool axes = s.K == 1 && s.b1 <= s.b1 + 0.25 * s.b2;
      const std::string need =
          s.K > 1 ? std::string("min_psi b(psi) h delta^4 > 16 (Q66 - Q12) / (9 pi^2)")
                  : std::string(axes ? "3 [3 (Q11 - Q12) - 2 Q66] / (2 pi)" : "3 [6 Q66 - (Q11 - Q12)] / (2 pi)") +
                        " > 16 (Q66 - Q12) / (9 pi^2)";
      p.error(diag, "C44",
              "the critical stretch of eq. 26 has no real value for this crystal: its denominator, proportional to "
              "b(psi) h delta^4 + 32 a / (9 pi^2) with a = (Q12 - Q66) / 2, is " +
                  format_sig(low, 4) + " Pa <= 0" +
                  (s.K == 1 ? std::string(" along psi = ") + (axes ? "0" : "45") + " deg" : "") +
                  " (K = " + std::to_string(s.K) + ", min b = " + format_sig(s.minimum(), 4) +
                  "). The limit is in the " + (scene.plane == Plane::Stress ? "plane-stress" : "plane-strain") +
                  " reduced stiffnesses (Q11 = " + format_sig(crystal.Q.Q11, 4) +
                  ", Q12 = " + format_sig(crystal.Q.Q12, 4) + ", Q66 = " + format_sig(crystal.Q.Q66, 4) +
                  " Pa), not in the Zener ratio alone (A = " + format_sig(crystal.zener(), 4) + "): it needs " + need +
                  ". What you can do: a crystal with a smaller C44 against C12, damage.critical_stretch instead of the "
                  "fracture constants, or the elastic run without [damage].");
    }
  }
  return s;
}

void add_harmonics_key(Schema& schema) {
  schema.string("harmonics")
      .with_default(std::string("auto"))
      .with_doc(
          "higher cubic harmonics cos(8 psi), ... in b(psi) (theory.md §3.2): \"auto\" adds the fewest that give "
          "min b >= 0.1 mean b (none where the paper's form does), \"off\" is the paper's form, \"1\" to \"8\" a "
          "number of terms K");
}

}  // namespace pdsim
