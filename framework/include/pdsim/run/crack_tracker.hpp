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
// On several ranks the metrics read the cracked flags of the whole lattice
// on rank 0 (gathered_lattice.hpp): every rank calls every method, in the
// same order; the rows, the centreline and the crack figures of fill are
// rank 0's, and every rank knows whether the crack has initiated.
#include <iosfwd>
#include <vector>

#include "pdsim/model/model.hpp"
#include "pdsim/run/crack_analysis.hpp"
#include "pdsim/run/gathered_lattice.hpp"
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
  // The lattice the metrics read (the whole one, on rank 0).
  const GatheredLattice& lattice() const { return lattice_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);
  // After every rank loaded its checkpoint: whether the crack has
  // initiated, which rank 0 alone knows (collective).
  void agree_after_load() { initiated_ = lattice_.agree(initiation_time_ >= 0); }

 private:
  double threshold_;
  GatheredLattice lattice_;
  // Per cell of the lattice: the damage reaches the threshold, when last
  // looked at (refresh).
  std::vector<unsigned char> cracked_;
  bool initiated_ = false;                   // known on every rank
  std::vector<unsigned char> initial_zone_;  // per cell
  std::vector<unsigned char> near_zone_;     // per cell: within 1.5 dx of the zone
  std::vector<Vec2> origins_;
  std::vector<int> anchor_;  // per cell: the root whose notch or tip it lies at (-1: none)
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
  // Reads the model's damage into cracked_ (collective).
  void refresh(const Model& model);
  // Looks for initiation in cracked_, and tells every rank whether the
  // crack has initiated (collective).
  void find_initiation(double t);
  // The connected crack of theory.md §14: per cell, 1 for a cracked point
  // connected to a root or to the initial zone; its length and tip.
  struct Connected {
    std::vector<unsigned char> cells;
    double length = 0.0;
    Vec2 tip{};
    bool reached_boundary = false;
  };
  Connected connected_crack(const Model& model) const;
  std::vector<Vec2> measured_from() const;
  void observe_pieces(double t);
};

}  // namespace pdsim
