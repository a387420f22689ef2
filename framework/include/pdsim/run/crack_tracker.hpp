#pragma once
// Fracture metrics of theory.md §10, with its defaults:
// - a point is cracked when its damage reaches the threshold (0.4);
// - initiation: the first time a cracked point lies outside the initial
//   damage zone (points cracked at t = 0, or within dx of a notch surface;
//   a pre-crack counts as a notch of zero width, so points within dx of a
//   pre-crack segment are in the zone too);
// - length: the largest distance from a notch root or pre-crack tip to a
//   cracked point outside the initial zone and connected (8 neighbours,
//   through cracked points of any kind) to a root or to a point of the
//   initial zone, whatever that point's damage (seeds: cracked points
//   within 1.5 dx of a root or of a zone point);
// - average speed: the length at the end, or when the crack first reaches
//   the outer boundary, over the time since initiation (at least one step);
//   the speed before link-up ends instead at the last sample before cracks
//   from two roots link up, when that comes first;
// - link-up, separate pieces, centreline and the misorientation of the
//   boundaries in the process zone: crack_analysis.hpp.
// Initiation is found on the step it happens (watch); the length, the
// boundary and the link-up are sampled (observe, the rows of crack.csv).
// On several ranks (docs/mpi.md "Damage over ranks") every rank calls every
// method, in the same order.  Each rank finds initiation among its own
// points, and the ranks agree on the first in row-major order.  For the
// rest, rank 0 holds sparse sets of cells: the initial zone and the anchors
// (sent once), and at each sample the cracked cells the ranks send it.
// No process holds a per-cell array of the whole lattice.  The rows, the
// centreline and the crack figures of fill are rank 0's; every rank knows
// whether and when the crack initiated.
#include <iosfwd>
#include <memory>
#include <vector>

#include "pdsim/model/model.hpp"
#include "pdsim/run/crack_analysis.hpp"
#include "pdsim/run/run_summary.hpp"

namespace pdsim {

struct CrackRow {
  double time, length, tip_x, tip_y;
};

class CrackTracker {
 public:
  CrackTracker(const Model& model, double threshold);
  // Samples the damage field at time t (a row of crack.csv).
  void observe(const Model& model, double t);
  // Called after every step: until initiation, looks at the damage field on
  // each step where a bond broke, so that initiation is found on its step
  // whatever the sampling interval.  Cheap on the other steps.
  void watch(const Model& model, double t);
  void fill(CrackSummary& s, const Model& model);
  // The centreline of the connected crack in the model's damage field now.
  Centreline centreline(const Model& model);
  const std::vector<CrackRow>& rows() const { return rows_; }
  const std::vector<Vec2>& origins() const { return origins_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);
  // After every rank loaded its checkpoint: the ranks agree on whether the
  // crack has initiated (collective).
  void agree_after_load();

 private:
  double threshold_;
  LatticeFrame frame_;
  std::shared_ptr<const RankLinks> links_;  // null: one process
  bool root_ = true;                        // this process evaluates the metrics
  bool initiated_ = false;                  // known on every rank
  // The initial damage zone: this rank's cells of it, and on the process
  // that evaluates the metrics all of them, the cells within 1.5 dx of them
  // and the anchors.
  CellSet zone_mine_, zone_, near_zone_;
  CellAnchors anchors_;
  // The cracked cells of the whole lattice at the last sample (there).
  CellSet cracked_;
  std::vector<Vec2> origins_;
  std::vector<CrackRow> rows_;
  double initiation_time_ = -1.0;
  double boundary_time_ = -1.0;
  double boundary_length_ = 0.0;
  Vec2 first_point_{};
  std::size_t alive_seen_ = 0;                           // alive bonds when the damage was last looked at
  double last_time_ = 0.0;                               // time of the last watched step
  double step_ = 0.0;                                    // its step length
  double link_time_ = -1.0;                              // first sample with cracks from two roots joined
  double pre_link_time_ = -1.0, pre_link_length_ = 0.0;  // the sample before it
  SeparatePieces separate_{};                            // at the last sample
  // This rank's cracked cells now.
  CellSet cracked_here(const Model& model) const;
  // The whole lattice's cracked cells into cracked_, there (collective).
  void gather_cracked(const Model& model);
  // Looks for initiation among this rank's cracked cells; the ranks agree
  // on the first (collective).
  void find_initiation(const Model& model, const CellSet& mine, double t);
  // The connected crack of theory.md §14: the cracked cells connected to a
  // root or to the initial zone, outside it; its length and tip.
  struct Connected {
    CellSet cells;
    double length = 0.0;
    Vec2 tip{};
    bool reached_boundary = false;
  };
  Connected connected_crack(const Model& model) const;
  // The grain boundaries in the crack's process zone, on rank 0
  // (collective).
  BoundaryMisorientation process_zone_misorientation(const Model& model, const CellSet& in_crack) const;
  // The collectives of a split run; on one process the process's own values.
  std::int64_t sum(std::int64_t mine) const;
  template <class T>
  std::vector<T> gather_to_root(const std::vector<T>& mine) const;
  template <class T>
  std::vector<T> broadcast_from_root(const std::vector<T>& there) const;
  std::vector<Vec2> measured_from() const;
  void observe_pieces(double t);
};

}  // namespace pdsim
