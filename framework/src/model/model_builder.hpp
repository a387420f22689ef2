#pragma once
// Set-up of a Model from a scene (private to the framework library).
#include <array>
#include <memory>
#include <unordered_set>

#include "pdsim/model/model.hpp"
#include "pdsim/scene/scene.hpp"

namespace pdsim {

class Microstructure;

class ModelBuilder {
 public:
  ModelBuilder(const Scene& scene, const Registry& registry, ModelNeeds needs, std::shared_ptr<const RankLinks> ranks);
  std::unique_ptr<Model> build();

 private:
  // One bond's value per channel (Channel order; 0 where not held).
  using BondValues = std::array<double, kChannelCount>;
  // The classes of the points for the stencil kernels (bond_builder.cpp).
  struct PointClasses {
    std::vector<unsigned char> bulk;             // per cell: the whole family exists
    std::vector<unsigned char> cut;              // per cell: a pre-crack cuts one of its bonds
    std::vector<int> table_of;                   // per cell: deep table, or -1 (shallow)
    std::vector<std::ptrdiff_t> representative;  // per deep table: one of its points
    std::vector<int> bond_class;                 // per cell: bond class (bond_system.hpp), -1 off the body
  };

  void create_plugins();
  Subdomain split_rows(int nx, int ny, int radius, Vec2 origin, double dx) const;
  void build_lattice();
  void assign_grains();
  void apply_boundaries();
  void mark_no_fail();
  void find_precracks();
  void compute_corrections();
  void report_fallbacks();
  void gather_fallbacks(Vec2& worst_at);
  void build_bonds();
  PointClasses classify_points() const;
  void merge_short_deep_runs(std::vector<int>& table_of) const;
  void cut_segments(const PointClasses& pc);
  void fill_deep_tables(const std::vector<std::ptrdiff_t>& representative);
  void assign_bond_classes(PointClasses& pc) const;
  int count_pieces(const PointClasses& pc, const Segment& s) const;
  void fill_segment_bonds(const PointClasses& pc);
  struct PiecePool;  // pool entries by (offset, class, class), bond_builder.cpp
  void fill_pieces(const PointClasses& pc, const Segment& s, PiecePool& pool);
  void count_families();
  void build_neighbour_list();
  void allocate_fields();
  void keep_owned_rows();
  void make_blocks();
  // Sums over the ranks (one process: the value itself).
  std::int64_t sum_over_ranks(std::int64_t mine) const;
  // Per-rank counts added element by element (every rank's vector the same size).
  std::vector<double> sum_over_ranks(const std::vector<double>& mine) const;
  bool owned(std::ptrdiff_t c) const;

  std::vector<std::ptrdiff_t> side_cells(Side side, int layers, bool fictitious) const;
  BondValues bond_coefs(std::ptrdiff_t k, int o) const;
  bool is_cracked(std::ptrdiff_t k, int o) const {
    return !cracked_.empty() && cracked_.count(static_cast<std::uint64_t>(k) * stencil_size_ + o) > 0;
  }

  const Scene& scene_;
  const Registry& registry_;
  ModelNeeds needs_;
  std::shared_ptr<const RankLinks> ranks_;
  std::unique_ptr<Model> m_;
  std::shared_ptr<Microstructure> microstructure_;
  SideLayers layers_;
  int body_i0_ = 0, body_j0_ = 0, body_nx_ = 0, body_ny_ = 0;  // body cells inside the grid
  std::unordered_set<std::uint64_t> cracked_;
  // Whether a pre-crack cuts a bond on any rank: every rank of a split run
  // then keeps bond state, even one whose rows no pre-crack reaches.
  bool precracks_anywhere_ = false;
  std::size_t stencil_size_ = 0;
  PointFactors factors_;
  std::vector<EnergyTerm> terms_;
  mutable std::vector<double> term_factors_;  // bond_coefs' G per energy term, reused
};

// A bond exists when its neighbour does and the visibility rule keeps it
// (docs/theory.md §4): a hidden bond is treated as a missing neighbour.
inline bool bond_exists(const Model& m, std::ptrdiff_t k, int o) {
  return m.grid.exists(k + m.bonds.stencil.lin[o]) && m.hidden_bonds.visible(k, o);
}

}  // namespace pdsim
