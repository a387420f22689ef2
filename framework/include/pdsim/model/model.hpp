#pragma once
// The assembled discretisation of a scene: lattice, grains, boundary groups,
// bonds and fields, plus the plugins that act on them.  Model::build does
// all set-up; the integrators drive it through internal_force() and friends.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pdsim/geometry/body.hpp"
#include "pdsim/geometry/visibility.hpp"
#include "pdsim/interfaces/corrections.hpp"
#include "pdsim/interfaces/damage.hpp"
#include "pdsim/interfaces/material.hpp"
#include "pdsim/lattice/bond_system.hpp"
#include "pdsim/lattice/grid.hpp"
#include "pdsim/model/boundary.hpp"
#include "pdsim/model/fields.hpp"
#include "pdsim/model/global_sum.hpp"
#include "pdsim/model/subdomain.hpp"

namespace pdsim {

class Scene;
class Registry;

struct ModelNeeds {
  bool velocities = false;  // dynamics
};

class Model {
 public:
  // ranks: the ranks the lattice is split over (docs/mpi.md "Subdomains");
  // null, or one rank: this process holds the whole lattice.
  static std::unique_ptr<Model> build(const Scene& scene, const Registry& registry, ModelNeeds needs,
                                      std::shared_ptr<const RankLinks> ranks = nullptr);

  // --- the discretisation
  SceneContext context;
  Body body;
  Grid grid;
  // Existing cells, row-major; on several ranks the owned ones only (the
  // grid also holds the ghost rows of subdomain.hpp).
  std::vector<std::ptrdiff_t> points;
  std::vector<int> grain;                  // per cell (empty: one grain)
  std::vector<double> orientation_deg;     // per grain
  std::vector<Vec2> grain_seeds;           // per grain, when a generator gave them
  std::vector<unsigned char> constrained;  // per cell, kConstrainX | kConstrainY
  std::vector<unsigned char> no_fail;      // per cell (empty: none)
  std::vector<BoundaryGroup> boundaries;
  BondSystem bonds;
  std::vector<std::pair<std::ptrdiff_t, int>> precracked;  // (cell, offset) cut by a pre-crack
  HiddenBonds hidden_bonds;  // (cell, offset) removed by the visibility rule (docs/theory.md §4)
  Fields fields;
  // Every global sum over the points, in the fixed block order (global_sum.hpp).
  GlobalSum sums;
  // The rows this rank holds and the ranks it talks to (one process: the
  // whole lattice, no links).
  Subdomain subdomain;
  std::shared_ptr<const RankLinks> links;
  double density = 0.0;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> figures;  // model facts for summary.json
  std::string correction_name;                          // corrections.surface
  std::size_t correction_fallback_points = 0;           // moment correction: scalar-rule points (theory.md §5.2)
  std::vector<unsigned char> correction_fallback;       // per cell (moment correction only)
  // The continuum a reference solver (pdsim compare) solves, per grain: the
  // physical material as the scene states it, or the model's own continuum;
  // empty: the material's stiffness().  Set by the comparison before a solve.
  std::vector<Stiffness> reference_stiffness;

  // --- plugins
  std::shared_ptr<Material> material;
  std::shared_ptr<DamageModel> damage;
  std::shared_ptr<SurfaceCorrection> surface_correction;
  std::shared_ptr<VolumeCorrection> volume_correction;

  // --- evaluation (threads over blocks; results independent of the count)
  // Nonlinear internal force into fields.fx/fy; with test_damage, bonds
  // beyond their critical extension break first.
  void internal_force(bool test_damage);
  // The linearised operator applied to (ux, uy), written to (fx, fy).
  void linear_force(const double* ux, const double* uy, double* fx, double* fy);
  // Strain energy density per cell (W, sized cells()); internal_force or the
  // precompute must have run for the current displacement.
  void energy_density(std::vector<double>& W);
  double strain_energy();
  // Gershgorin row bound and stiffness diagonal per cell (theory.md §7).
  void stiffness_rows(std::vector<double>& bound, std::vector<double>& diag_x, std::vector<double>& diag_y);
  // Damage index per cell (theory.md §6, eq. 28), 0 where there is no bond state.
  std::vector<double> damage_index() const;
  // Broken bonds (pre-cracks excluded) and those of them joining two grains,
  // each bond counted from both ends.
  void broken_bond_counts(std::size_t& broken, std::size_t& intergranular) const;

  // --- facts
  bool dynamic() const { return !fields.vx.empty(); }
  double cell_volume() const { return bonds.stencil.cell_volume; }
  std::size_t material_points() const { return grid.count(PointKind::Material); }
  std::size_t point_bytes() const;
  int grain_of(std::ptrdiff_t c) const { return grain.empty() ? 0 : grain[c]; }
  Stiffness continuum_stiffness(int grain) const {
    return reference_stiffness.empty() ? material->stiffness(grain)
                                       : reference_stiffness[static_cast<std::size_t>(grain)];
  }
  const std::vector<Block>& blocks() const { return blocks_; }
  // Nonlinear force evaluations (internal_force) and the time in them; the
  // linear operator (CG, the stable step) is counted apart, so that bond
  // visits per second compare like with like.
  std::size_t force_evaluations() const { return force_evaluations_; }
  double force_seconds() const { return force_seconds_; }
  std::size_t linear_evaluations() const { return linear_evaluations_; }
  double linear_seconds() const { return linear_seconds_; }
  // Bytes this rank has sent to its neighbours for the ghost rows.
  std::size_t halo_bytes_sent() const { return halo_bytes_sent_; }

  // Copies the owned rows the neighbour ranks hold as ghosts into their
  // ghost rows, for per-cell arrays (null ones are skipped); nothing on one
  // process.  Every rank calls it with the same arrays.
  void refresh_ghosts(std::span<double* const> arrays) const;

 private:
  friend class ModelBuilder;
  KernelArgs kernel_args(FieldView view, bool test_damage);
  template <class Phase1, class Phase2>
  void two_phase(Phase1&& first, Phase2&& second, std::span<double* const> between = {});
  // What phase one of the force writes and phase two reads at neighbours.
  std::array<double*, 4> dilatations();

  std::vector<Block> blocks_;
  std::size_t force_evaluations_ = 0;
  double force_seconds_ = 0.0;
  std::size_t linear_evaluations_ = 0;
  double linear_seconds_ = 0.0;
  mutable std::size_t halo_bytes_sent_ = 0;  // refresh_ghosts of output fields counts too
};

}  // namespace pdsim
