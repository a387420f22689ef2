// bb_cubic: the bond-based cubic baseline with Type-1 and Type-2 bonds (De
// Meo et al.; theory.md §3.4), the model the paper sets out to improve.
//   every bond is Type-1:             c1 = 12 (Q11 - Q12) / (pi h delta^3)
//   psi = pi/4 + k pi/2 (within tol): Type-2 as well, adding
//                                     c2 = 4 (3 Q12 - Q11) / S2,
//   S2 = sum over the Type-2 bonds of a complete bulk family of |xi| w.
// It has no free shear constant: it forces Q66 = Q12 (alpha-Fe: 56 GPa
// instead of 116 GPa).  On a square lattice exact Type-2 directions exist
// only for gamma = 0 mod 45 deg and a few rational angles; elsewhere S2 = 0
// and the model is the isotropic c1 model, which is reported, not hidden.
// The critical stretch uses the Type-1 constant: s0 = sqrt(4 Gc(psi) / (c1 h delta^4)).
#include <cmath>
#include <numbers>

#include "pdsim/core/errors.hpp"
#include "pdsim/materials/bond_model.hpp"
#include "pdsim/materials/cubic_crystal.hpp"
#include "pdsim/materials/finite_constants.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

bool is_type2(double psi, double tol) {
  const double q = std::numbers::pi / 2.0;
  double r = std::fmod(psi - std::numbers::pi / 4.0, q);
  if (r > q / 2.0) r -= q;
  if (r < -q / 2.0) r += q;
  return std::abs(r) <= tol;
}

double type1_constant(const ReducedStiffness& q, double h, double delta) {
  return 12.0 * (q.Q11 - q.Q12) / (std::numbers::pi * h * std::pow(delta, 3));
}

// Does any lattice direction within the family radius (delta + dx/2, the
// larger of the two volume schemes) lie on a Type-2 direction of gamma?
bool lattice_has_type2(double gamma, double tol, double dx, double delta) {
  const double r = (delta + 0.5 * dx) / dx;
  const int R = static_cast<int>(std::floor(r));
  for (int dj = -R; dj <= R; ++dj) {
    for (int di = -R; di <= R; ++di) {
      if ((di || dj) && di * di + dj * dj <= r * r && is_type2(std::atan2(dj, di) - gamma, tol)) return true;
    }
  }
  return false;
}

std::string c2_message(const CubicCrystal& c) {
  return "bb_cubic cannot represent this crystal with Type-2 bonds: 3 Q12 - Q11 = " +
         format_sig(3.0 * c.Q.Q12 - c.Q.Q11, 4) +
         " Pa is negative, so the Type-2 constant c2 = 4 (3 Q12 - Q11) / S2 would be negative (theory.md §3.4). "
         "Unlike osb_cubic, whose bond constant can take cubic harmonics (theory.md §3.2), the bond-based "
         "baseline has no such freedom: its Type-1/Type-2 split fixes c2 by the stiffness. What you can do: use "
         "osb_cubic, which has no such restriction, or an orientation without Type-2 "
         "bonds on the lattice (then bb_cubic is the isotropic c1 model).";
}

void check(const PluginArgs& args, Diagnostics& diag) {
  const Params& p = args.params;
  check_fracture_keys(p, args.scene, diag);
  const double C11 = p.real("C11"), C12 = p.real("C12");
  if (!(C11 > std::abs(C12) && C11 + 2.0 * C12 > 0.0)) {
    p.error(diag, "C12", "the cubic stiffness is not positive definite (need C11 > |C12| and C11 + 2 C12 > 0)");
    return;
  }
  const CubicCrystal c = CubicCrystal::from(p, args.scene);
  if (!check_finite_constants(p, {"C11", "C12", "C44"},
                              {{"Q11", c.Q.Q11},
                               {"Q12", c.Q.Q12},
                               {"Q66", c.Q.Q66},
                               {"c1", type1_constant(c.Q, args.scene.thickness, args.scene.horizon)}},
                              diag)) {
    return;
  }
  // A single crystal's Type-2 directions are known now; a polycrystal's once
  // its grains exist (prepare).
  const bool single = !args.scene.has_microstructure;
  const double gamma = std::fmod(p.real_or("orientation_deg", 0.0), 360.0) * std::numbers::pi / 180.0;
  if (3.0 * c.Q.Q12 - c.Q.Q11 < 0.0 && single &&
      lattice_has_type2(gamma, p.real("type2_tolerance"), args.scene.spacing, args.scene.horizon)) {
    p.error(diag, "C12", c2_message(c));
  }
}

class BbCubic final : public BondBasedMaterial {
 public:
  explicit BbCubic(const PluginArgs& args) : scene_(args.scene), params_(args.params) {
    crystal_ = CubicCrystal::from(args.params, scene_);
    rho_ = args.params.real("density");
    tol_ = args.params.real("type2_tolerance");
    c1_ = type1_constant(crystal_.Q, scene_.thickness, scene_.horizon);
  }

  void set_grains(const std::vector<double>& orientation) override { crystal_.gamma = orientation; }
  int grain_count() const override { return static_cast<int>(crystal_.gamma.size()); }

  // S2 per grain from the complete family (theory.md §3.4); never divides by 0.
  void prepare(const Stencil& st) override {
    c2_.assign(crystal_.gamma.size(), 0.0);
    type2_offsets_.assign(crystal_.gamma.size(), 0);
    for (std::size_t g = 0; g < crystal_.gamma.size(); ++g) {
      double S2 = 0.0;
      for (int o = 0; o < st.size(); ++o) {
        if (is_type2(st.phi[o] - crystal_.gamma[g], tol_)) {
          S2 += st.length[o] * st.weight[o];
          ++type2_offsets_[g];
        }
      }
      if (S2 > 0.0) {
        if (3.0 * crystal_.Q.Q12 - crystal_.Q.Q11 < 0.0) params_.fail("C12", c2_message(crystal_));
        c2_[g] = 4.0 * (3.0 * crystal_.Q.Q12 - crystal_.Q.Q11) / S2;
      }
    }
  }

  double density() const override { return rho_; }
  std::vector<EnergyTerm> energy_terms() const override {
    const double tol = tol_;
    return {{"type1", [](double, double) { return 1.0; }, true},
            {"type2", [tol](double psi, double) { return is_type2(psi, tol) ? 1.0 : 0.0; }, false}};
  }
  // The crystal's true stiffness: the reference the comparison is about.
  Stiffness stiffness(int grain) const override { return crystal_.stiffness(grain); }

  double bond_constant(double phi, double, int gk, int gj, std::span<const double> G) const override {
    const double ck = directional_c(phi, gk, G);
    return gk == gj ? ck : harmonic_mean(ck, directional_c(phi, gj, G));
  }

  double critical_stretch(double phi, int gk, int gj) const override {
    double gc = crystal_.gc(phi - crystal_.gamma[gk]);
    if (gk != gj) gc = harmonic_mean(gc, crystal_.gc(phi - crystal_.gamma[gj]));
    return std::sqrt(4.0 * gc / (c1_ * scene_.thickness * std::pow(scene_.horizon, 4)));
  }

  void report(const Model& m, std::vector<std::string>& warnings,
              std::vector<std::pair<std::string, double>>& figures) const override {
    // Type-2 bonds of the actual lattice: bonds whose direction is Type-2 in
    // the grain of their point.
    std::size_t count = 0;
    const Stencil& st = m.bonds.stencil;
    for (auto k : m.points) {
      const double gamma = crystal_.gamma[m.grain_of(k)];
      for (int o = 0; o < st.size(); ++o) {
        if (m.grid.exists(k + st.lin[o]) && is_type2(st.phi[o] - gamma, tol_)) ++count;
      }
    }
    // On several ranks each counts the points it owns (docs/mpi.md).
    if (m.subdomain.split()) count = static_cast<std::size_t>(m.links->sum_all(static_cast<std::int64_t>(count)));
    figures.push_back({"type2_bonds", static_cast<double>(count / 2)});
    std::size_t without = 0;
    for (auto n : type2_offsets_) without += n == 0;
    if (without > 0) {
      warnings.push_back("bb_cubic: " + std::to_string(without) + " of " + std::to_string(type2_offsets_.size()) +
                         " grain orientations have no Type-2 bond on this lattice (type2_tolerance " +
                         format_sig(tol_, 3) +
                         " rad); there the model runs as the isotropic c1 model (theory.md §3.4)");
    }
  }

 private:
  double directional_c(double phi, int g, std::span<const double> G) const {
    return G[0] * c1_ + (is_type2(phi - crystal_.gamma[g], tol_) ? G[1] * c2_[g] : 0.0);
  }

  SceneContext scene_;
  Params params_;
  CubicCrystal crystal_;
  double rho_ = 0, tol_ = 1e-6, c1_ = 0;
  std::vector<double> c2_;
  std::vector<int> type2_offsets_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Material;
  d.name = "bb_cubic";
  d.description = "bond-based cubic baseline with Type-1/Type-2 bonds (De Meo et al.; theory.md §3.4)";
  add_cubic_keys(d.schema);
  d.schema.real("type2_tolerance")
      .with_unit("rad")
      .at_least(0.0)
      .below(0.785)
      .with_default(1e-6)
      .with_doc("a bond is Type-2 when psi is within this of pi/4 + k pi/2");
  add_density_key(d.schema);
  add_fracture_keys(d.schema);
  d.check = check;
  d.create = [](const PluginArgs& a) { return std::make_unique<BbCubic>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
