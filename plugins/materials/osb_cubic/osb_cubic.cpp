// osb_cubic: the paper's improved ordinary state-based model for cubic
// crystals of any orientation (theory.md §3.2), with the gamma-free constants
//   a  = (Q12 - Q66) / 2
//   b1 = 3 [3 (Q11 - Q12) - 2 Q66] / (2 pi h delta^4)
//   b2 = 24 [2 Q66 - (Q11 - Q12)] / (pi h delta^4)
//   d  = 2 / (pi h delta^3)
// and b(psi) = b1 + b2 sin^2 psi cos^2 psi, psi = phi - gamma.  These are
// eq. 20 with k = pi cos(4 gamma) cancelled (errata E2): eq. 20 as printed is
// 0/0 at 22.5 and 67.5 deg and is never evaluated.  Anisotropy enters only
// through psi.  Crystals the paper's form cannot represent (A >= 3 or
// A <= 1/3) get higher cubic harmonics sum_k c_k cos(4 k psi) in b(psi)
// (theory.md §3.2, key `harmonics`; osb_cubic_shape.cpp), a third energy
// term.  Surface correction: separate factors for the b1 and the b2 part
// (theory.md §5).  Between grains: harmonic mean of the directional b (E7).
#include <cmath>
#include <numbers>

#include "osb_cubic_shape.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/materials/bond_model.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

class OsbCubic final : public StateBasedMaterial {
 public:
  explicit OsbCubic(const PluginArgs& args) : scene_(args.scene) {
    Diagnostics diag;
    shape_ = osb_cubic_shape(args.params, scene_, diag);
    diag.throw_if_errors();
    crystal_ = CubicCrystal::from(args.params, scene_);
    rho_ = args.params.real("density");
    k_ = osb_cubic_constants(crystal_.Q, scene_.thickness, scene_.horizon);
    set_state_constants(k_.a, k_.d, scene_.horizon);
  }

  void set_grains(const std::vector<double>& orientation) override { crystal_.gamma = orientation; }
  int grain_count() const override { return static_cast<int>(crystal_.gamma.size()); }
  double density() const override { return rho_; }
  std::vector<EnergyTerm> energy_terms() const override {
    std::vector<EnergyTerm> t{{"isotropic", [](double, double) { return 1.0; }, true},
                              {"cubic", [](double psi, double) { return cubic_factor(psi); }, true}};
    if (shape_.K > 1) {
      // In units of mean b; no second or fourth moment (theory.md §3.2).
      const CubicBondShape s = shape_;
      t.push_back({"harmonics", [s](double psi, double) { return s.harmonics(psi) / s.mean(); }, true});
    }
    return t;
  }
  Stiffness stiffness(int grain) const override { return crystal_.stiffness(grain); }

  // b' = Gb1 b1 + Gb2 b2 sin^2 psi cos^2 psi (eq. 25 without the stray unit
  // vector, E4), + Gh sum_k c_k cos(4 k psi) with harmonics; across a grain
  // boundary the harmonic mean of both grains'.
  double bond_constant(double phi, double, int gk, int gj, std::span<const double> G) const override {
    const double bk = corrected_b(phi - crystal_.gamma[gk], G);
    if (gk == gj) return bk;
    return harmonic_mean(bk, corrected_b(phi - crystal_.gamma[gj], G));
  }

  // Eq. 26 with Gc(psi) = K_Ic^2 / E(psi) (eq. 27); across a grain boundary
  // with the harmonic means of b and Gc (eq. 29 before beta).
  double critical_stretch(double phi, int gk, int gj) const override {
    const double h = scene_.thickness, delta = scene_.horizon;
    double b = directional_b(phi - crystal_.gamma[gk]);
    double gc = crystal_.gc(phi - crystal_.gamma[gk]);
    if (gk != gj) {
      b = harmonic_mean(b, directional_b(phi - crystal_.gamma[gj]));
      gc = harmonic_mean(gc, crystal_.gc(phi - crystal_.gamma[gj]));
    }
    const double denom = b * h * std::pow(delta, 5) + 8.0 / 9.0 * k_.a * k_.d * k_.d * h * h * std::pow(delta, 7);
    return std::sqrt(gc / denom);
  }

  double directional_b(double psi) const { return shape_.value(psi); }

  // The chosen K, the coefficients c_k / mean b (named by the harmonic, c8 for
  // cos 8 psi) and min b / mean b, for the log and summary.json.
  void report(const Model&, std::vector<std::string>& warnings,
              std::vector<std::pair<std::string, double>>& figures) const override {
    if (!shape_.acceptable()) {
      warnings.push_back("osb_cubic: this crystal (A = " + format_sig(crystal_.zener(), 4) + ") needs K = " +
                         std::to_string(shape_.K) + " cubic harmonics to keep b(psi) positive, and min b / mean b = " +
                         format_sig(shape_.minimum() / shape_.mean(), 3) + " is still below " +
                         format_sig(kHarmonicsMinOverMean, 2) +
                         ": bonds near its softest directions are weak (theory.md §3.2)");
    }
    figures.push_back({"harmonics_K", static_cast<double>(shape_.K)});
    for (int k = 2; k <= shape_.K; ++k) {
      figures.push_back({"harmonics_c" + std::to_string(4 * k) + "_over_mean_b", shape_.c[k - 2] / shape_.mean()});
    }
    figures.push_back({"min_b_over_mean_b", shape_.minimum() / shape_.mean()});
  }

 private:
  double corrected_b(double psi, std::span<const double> G) const {
    const double b = G[0] * k_.b1 + G[1] * k_.b2 * cubic_factor(psi);
    return shape_.K > 1 ? b + G[2] * shape_.harmonics(psi) : b;
  }

  SceneContext scene_;
  CubicCrystal crystal_;
  double rho_ = 0;
  OsbCubicConstants k_{};
  CubicBondShape shape_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Material;
  d.name = "osb_cubic";
  d.description = "the paper's improved state-based model for cubic crystals of any orientation (theory.md §3.2)";
  add_cubic_keys(d.schema);
  add_density_key(d.schema);
  add_fracture_keys(d.schema);
  add_harmonics_key(d.schema);
  d.check = [](const PluginArgs& a, Diagnostics& diag) {
    check_fracture_keys(a.params, a.scene, diag);
    osb_cubic_shape(a.params, a.scene, diag);
  };
  d.create = [](const PluginArgs& a) { return std::make_unique<OsbCubic>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
