#pragma once
// Set-up of a Model from a scene (private to the framework library).
#include <memory>
#include <unordered_set>

#include "pdsim/model/model.hpp"
#include "pdsim/scene/scene.hpp"

namespace pdsim {

class Microstructure;

class ModelBuilder {
 public:
  ModelBuilder(const Scene& scene, const Registry& registry, ModelNeeds needs);
  std::unique_ptr<Model> build();

 private:
  struct BondCoefs {
    double gd = 0.0, cb = 0.0, ecrit = 0.0;
  };

  void create_plugins();
  void build_lattice();
  void assign_grains();
  void apply_boundaries();
  void mark_no_fail();
  void find_precracks();
  void compute_corrections();
  void report_fallbacks();
  void build_bonds();
  void build_neighbour_list();
  void allocate_fields();
  void make_blocks();

  std::vector<std::ptrdiff_t> side_cells(Side side, int layers, bool fictitious) const;
  BondCoefs bond_coefs(std::ptrdiff_t k, int o) const;
  bool is_cracked(std::ptrdiff_t k, int o) const {
    return !cracked_.empty() && cracked_.count(static_cast<std::uint64_t>(k) * stencil_size_ + o) > 0;
  }

  const Scene& scene_;
  const Registry& registry_;
  ModelNeeds needs_;
  std::unique_ptr<Model> m_;
  std::shared_ptr<Microstructure> microstructure_;
  SideLayers layers_;
  int body_i0_ = 0, body_j0_ = 0, body_nx_ = 0, body_ny_ = 0;  // body cells inside the grid
  std::unordered_set<std::uint64_t> cracked_;
  std::size_t stencil_size_ = 0;
  PointFactors factors_;
  std::vector<EnergyTerm> terms_;
};

}  // namespace pdsim
