#pragma once
// Material plugins (theory.md §3).  A material tells the framework its bond
// constants, energy terms for the surface correction and critical stretch,
// and runs its bond kernels per block of points.  The framework owns the
// phase order of a force evaluation (as in Peridigm): damage test
// inside the force pass, precompute (dilatation) for every block, then force
// for every block; one virtual call per block, never per bond.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "pdsim/lattice/bond_system.hpp"
#include "pdsim/model/fields.hpp"
#include "pdsim/plugin/plugin_api.hpp"

namespace pdsim {

// A part of the bond energy with its own surface-correction factor (theory.md §5).
struct EnergyTerm {
  std::string name;
  // Weight of the term in a bond at angle psi = phi - gamma in the crystal
  // frame with length |xi| = r (m), relative to the term's constant: 1 for an
  // isotropic part, sin^2 cos^2 for the cubic part of osb_cubic, an indicator
  // for Type-2 bonds, 1 - r / delta for a conical micromodulus.  The energy
  // correction integrates it against the continuum (theory.md §5.1), so it
  // must follow the bond constant's own dependence on psi and r.
  std::function<double(double psi, double r)> weight;
  // The reference energy is the continuum integral (true) or the sum over a
  // complete bulk family (false, for terms that live on lattice directions).
  bool continuum_reference = true;
  // Whether weight depends on r: then the continuum reference integrates it
  // over the horizon; else the radial integral is delta^3 / 3 in closed form.
  bool length_dependent = false;
};

// In-plane continuum stiffness in the global frame, Voigt (xx, yy, xy) with
// engineering shear (theory.md §2).
struct Stiffness {
  double R11 = 0, R12 = 0, R16 = 0, R22 = 0, R26 = 0, R66 = 0;
};

// A range of work for one kernel call: segments [begin, end), or listed
// points [begin, end) when the neighbour-list path is used.
struct Block {
  std::size_t begin = 0, end = 0;
};

struct KernelArgs {
  const BondSystem& bonds;
  std::uint64_t* alive = nullptr;      // stencil alive bits (bonds.alive, writable), or null
  std::uint8_t* list_alive = nullptr;  // neighbour-list alive flags (bonds.list.alive, writable)
  FieldView fields;
  bool damage = false;                    // test and break bonds in this pass
  std::uint8_t* near_critical = nullptr;  // bonds.near_critical (writable), or null
};

class Model;

class Material : public PluginObject {
 public:
  // Orientation of each grain in radians (one entry for a single crystal).
  // Called once, before any other query.
  virtual void set_grains(const std::vector<double>& orientation_rad) = 0;
  virtual int grain_count() const = 0;
  // Called once after set_grains with the lattice family, for models whose
  // constants depend on the discrete family (bb_cubic's Type-2 sum).
  virtual void prepare(const Stencil& stencil) { (void)stencil; }

  virtual double density() const = 0;  // kg/m^3
  // The per-bond coefficient channels the kernels read (bond_system.hpp):
  // stiffness for every model, dilatation for state-based ones.  The model
  // builder fills these, and critical_extension when a damage model is on.
  virtual ChannelSet channels() const = 0;
  bool uses_dilatation() const { return channels().has(Channel::Dilatation); }
  // d * delta: the dilatation of a bond sum (theory.md §3.1); 0 for bond-based.
  virtual double dilatation_constant() const { return 0.0; }
  virtual std::vector<EnergyTerm> energy_terms() const = 0;
  virtual Stiffness stiffness(int grain) const = 0;

  // Bond constant b' (or c') of a bond at global angle phi (rad) and
  // reference length |xi| = length (m) between points of grains gk and gj,
  // given the bond's surface-correction factor per energy term (G[t], one
  // per energy_terms() entry, 1 when uncorrected).  Units: c' in N/m^6
  // (f = w c' s e, theory.md §3.3), b' in N/m^7 (theory.md §3.1).
  // Set-up only, never in the hot loop: the kernels read it, times w / |xi|,
  // from the stiffness channel.
  virtual double bond_constant(double phi, double length, int grain_k, int grain_j,
                               std::span<const double> G) const = 0;
  // Critical stretch s0 of a bond (theory.md §6), before any grain-boundary factor.
  virtual double critical_stretch(double phi, int grain_k, int grain_j) const = 0;

  // Kernels.  precompute runs for all blocks before force runs for any.
  virtual void precompute(const KernelArgs& args, Block block) const = 0;
  virtual void force(const KernelArgs& args, Block block) const = 0;
  // The linearised operator (small displacements, no damage): same phases.
  virtual void linear_precompute(const KernelArgs& args, Block block) const = 0;
  virtual void linear_force(const KernelArgs& args, Block block) const = 0;
  // Strain energy density per point (after precompute); writes W[cell].
  virtual void energy_density(const KernelArgs& args, Block block, double* W) const = 0;
  // Per point, an upper bound of the absolute row sums of the linear
  // stiffness (Gershgorin, theory.md §7) and the diagonal of the stiffness, for
  // ADR's fictitious density, the stable step and CG's preconditioner.
  // Two phases like the force: pass 0 fills the scratch, pass 1 the result.
  virtual void stiffness_rows(const KernelArgs& args, Block block, int pass, double* scratch, double* bound,
                              double* diag_x, double* diag_y) const = 0;

  // Notes for the log and summary.json (e.g. the number of Type-2 bonds),
  // once the model is assembled.
  virtual void report(const Model& model, std::vector<std::string>& warnings,
                      std::vector<std::pair<std::string, double>>& figures) const {
    (void)model;
    (void)warnings;
    (void)figures;
  }
};

}  // namespace pdsim
