#include "pdsim/run/crack_tracker.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>

namespace pdsim {

namespace {
template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof(T));
}

// Arrays of plain numbers as the bytes the ranks exchange.
template <class T>
std::vector<std::uint8_t> bytes_of(const std::vector<T>& v) {
  std::vector<std::uint8_t> b(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  return b;
}
template <class T>
std::vector<T> values_of(const std::vector<std::uint8_t>& b) {
  std::vector<T> v(b.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), b.data(), v.size() * sizeof(T));
  return v;
}

// Alive bonds: the count changes exactly on the steps where bonds break, and
// costs a popcount per 64 bonds, so the tracker looks at the damage field
// on those steps only (docs/theory.md §10: initiation is a property of the
// run, not of the sampling interval).
std::size_t alive_bonds(const Model& m) {
  std::size_t n = 0;
  for (const std::uint64_t w : m.bonds.alive) n += static_cast<std::size_t>(std::popcount(w));
  for (const std::uint8_t a : m.bonds.list.alive) n += a != 0;
  return n;
}
}  // namespace

// The collectives of a split run, the process's own values on one process.
std::int64_t CrackTracker::sum(std::int64_t mine) const {
  return links_ ? links_->sum_all(mine) : mine;
}

template <class T>
std::vector<T> CrackTracker::gather_to_root(const std::vector<T>& mine) const {
  if (!links_) return mine;
  return values_of<T>(links_->gather_to_root(bytes_of(mine)));
}

template <class T>
std::vector<T> CrackTracker::broadcast_from_root(const std::vector<T>& there) const {
  if (!links_) return there;
  return values_of<T>(links_->broadcast_from_root(root_ ? bytes_of(there) : std::vector<std::uint8_t>{}));
}

// The initial damage zone of theory.md §10: points cracked at t = 0, or within dx
// of a notch surface.  A pre-crack is read as a notch of zero width whose
// two faces are the segment, so points within dx of a pre-crack segment
// (its tip included) belong to the zone as well: beside a pre-crack the
// damage index starts just under the threshold (about 0.39 at m = 3), and a
// few bonds breaking near the free edge would otherwise count as an
// initiation at the crack mouth instead of at its tip.
CrackTracker::CrackTracker(const Model& m, double threshold)
    : threshold_(threshold),
      frame_(LatticeFrame::of(m.grid, m.subdomain.total_rows)),
      links_(m.subdomain.split() ? m.links : nullptr),
      root_(!links_ || links_->rank == 0) {
  for (const auto& crack : m.body.cracks()) origins_.push_back(crack.to);
  for (const auto& cut : m.body.cutouts()) origins_.push_back(cut.shape->root());
  const Grid& g = m.grid;
  const double reach = g.dx() * (1.0 + 1e-9);
  const CellSet cracked = cracked_here(m);
  // Anchors: a point of the zone belongs to the pre-crack or cut-out it
  // lies at (roots in the order of origins_), and so does a point within
  // 1.5 dx of a root.  Cracks touching two anchors' roots have linked.
  CellAnchors anchors;
  const std::size_t ncracks = m.body.cracks().size();
  for (auto c : m.points) {
    const Vec2 p = g.position(c);
    const std::int64_t id = frame_.id(g, c);
    bool zone = contains(cracked, id) || m.body.distance_to_cutouts(p) <= reach;
    for (const auto& crack : m.body.cracks()) zone = zone || distance_to_segment(p, crack.from, crack.to) <= reach;
    if (zone) zone_mine_.push_back(id);
    for (std::size_t r = 0; r < origins_.size(); ++r) {
      const bool at_feature =
          zone && (r < ncracks ? distance_to_segment(p, m.body.cracks()[r].from, m.body.cracks()[r].to) <= reach
                               : m.body.cutouts()[r - ncracks].shape->distance_to_boundary(p) <= reach);
      if (at_feature || norm(p - origins_[r]) <= 1.5 * g.dx()) {
        anchors.cells.push_back(id);
        anchors.root.push_back(static_cast<int>(r));
        break;
      }
    }
  }
  alive_seen_ = static_cast<std::size_t>(sum(static_cast<std::int64_t>(alive_bonds(m))));
  zone_ = gather_to_root(zone_mine_);
  anchors_.cells = gather_to_root(anchors.cells);
  anchors_.root = gather_to_root(anchors.root);
  // Cells within 1.5 dx (the 8 neighbours) of a point of the zone, whatever
  // the damage of that point: a crack that starts there (at the corner of
  // a square notch, say) is connected to the notch from its first step.
  if (root_) near_zone_ = with_neighbours(frame_, zone_);
}

CellSet CrackTracker::cracked_here(const Model& m) const {
  const auto phi = m.damage_index();
  CellSet mine;
  for (auto c : m.points) {
    if (phi[c] >= threshold_) mine.push_back(frame_.id(m.grid, c));
  }
  return mine;
}

void CrackTracker::gather_cracked(const Model& m) {
  cracked_ = gather_to_root(cracked_here(m));
}

void CrackTracker::find_initiation(const Model& m, const CellSet& mine, double t) {
  if (initiated_) return;
  std::int64_t first = -1;
  for (const auto id : mine) {
    const auto c = m.grid.index(frame_.i_of(id), frame_.j_of(id) - m.grid.row0());
    if (!contains(zone_mine_, id) && m.grid.kind(c) == PointKind::Material) {
      first = id;
      break;
    }
  }
  // The lowest id over the ranks (exact: ids are far below 2^53).
  if (links_) {
    const double lowest = min_all(*links_, first >= 0 ? static_cast<double>(first) : HUGE_VAL);
    first = std::isfinite(lowest) ? static_cast<std::int64_t>(lowest) : -1;
  }
  if (first < 0) return;
  first_point_ = frame_.position(first);
  initiation_time_ = t;
  initiated_ = true;
}

void CrackTracker::watch(const Model& m, double t) {
  if (t > last_time_) step_ = t - last_time_;
  last_time_ = t;
  if (initiated_) return;  // the samples follow the crack from here
  const auto alive = static_cast<std::size_t>(sum(static_cast<std::int64_t>(alive_bonds(m))));
  if (alive == alive_seen_) return;
  alive_seen_ = alive;
  find_initiation(m, cracked_here(m), t);
}

// The points lengths are measured from: the roots, or without notch and
// pre-crack the first cracked point.
std::vector<Vec2> CrackTracker::measured_from() const {
  return origins_.empty() ? std::vector<Vec2>{first_point_} : origins_;
}

// The connected crack: cracked points connected (8 neighbours) to the
// initial zone or to a root.  Seeds: cracked points within 1.5 dx of a
// point of the zone or of a root.  The length: the largest distance from a
// root to a connected cracked point outside the initial zone.  The zone's
// own points (the faces of a pre-crack, cracked from t = 0, or the rim of a
// notch) connect the set but are the notch, not the crack: counted, the
// points of a pre-crack's mouth would add its length (0.4 mm in s43) from
// the first step on.
CrackTracker::Connected CrackTracker::connected_crack(const Model& m) const {
  const std::vector<Vec2> roots = measured_from();
  const double dx = frame_.dx;
  Connected out;
  out.tip = {std::nan(""), std::nan("")};
  std::vector<unsigned char> seen(cracked_.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t k = 0; k < cracked_.size(); ++k) {
    bool seed = contains(near_zone_, cracked_[k]);
    for (const auto& r : roots) seed = seed || norm(frame_.position(cracked_[k]) - r) <= 1.5 * dx;
    if (seed) {
      seen[k] = 1;
      stack.push_back(k);
    }
  }
  if (stack.empty() && origins_.empty()) {
    for (std::size_t k = 0; k < cracked_.size(); ++k) {
      if (norm(frame_.position(cracked_[k]) - first_point_) < 0.5 * dx) {
        seen[k] = 1;
        stack.push_back(k);
      }
    }
  }
  const Shape& outer = m.body.outer();
  while (!stack.empty()) {
    const auto k = stack.back();
    stack.pop_back();
    const Vec2 p = frame_.position(cracked_[k]);
    if (!contains(zone_, cracked_[k])) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& r : roots) d = std::min(d, norm(p - r));
      if (d > out.length) {
        out.length = d;
        out.tip = p;
      }
      if (outer.distance_to_boundary(p) <= 1.5 * dx) out.reached_boundary = true;
    }
    frame_.for_each_neighbour(cracked_[k], [&](std::int64_t n) {
      const auto at = find_cell(cracked_, n);
      if (at >= 0 && !seen[static_cast<std::size_t>(at)]) {
        seen[static_cast<std::size_t>(at)] = 1;
        stack.push_back(static_cast<std::size_t>(at));
      }
    });
  }
  // Only the connected points outside the zone are the crack.
  for (std::size_t k = 0; k < cracked_.size(); ++k) {
    if (seen[k] && !contains(zone_, cracked_[k])) out.cells.push_back(cracked_[k]);
  }
  return out;
}

// Link-up and separate pieces on this sample (crack_analysis.hpp).
void CrackTracker::observe_pieces(double t) {
  const CrackPieces pieces = crack_pieces(frame_, cracked_);
  const auto roots = roots_of_pieces(frame_, cracked_, pieces, anchors_);
  if (link_time_ < 0 && cracks_linked(roots)) {
    link_time_ = t;
    if (!rows_.empty() && rows_.back().time >= initiation_time_) {
      pre_link_time_ = rows_.back().time;
      pre_link_length_ = rows_.back().length;
    } else {  // linked on the sample it initiated
      pre_link_time_ = t;
      pre_link_length_ = 0.0;
    }
  }
  separate_ = separate_pieces(frame_, cracked_, pieces, roots, near_zone_, 2.0 * frame_.dx);
}

void CrackTracker::observe(const Model& m, double t) {
  // Before initiation a sample needs no more than each rank's own cells.
  if (!initiated_) find_initiation(m, cracked_here(m), t);
  if (initiated_) gather_cracked(m);
  if (!root_) return;
  if (!initiated_) {
    rows_.push_back({t, 0.0, std::nan(""), std::nan("")});
    return;
  }
  const Connected crack = connected_crack(m);
  if (crack.reached_boundary && boundary_time_ < 0) {
    boundary_time_ = t;
    boundary_length_ = crack.length;
  }
  observe_pieces(t);
  rows_.push_back({t, crack.length, crack.tip.x, crack.tip.y});
}

Centreline CrackTracker::centreline(const Model& m) {
  if (!initiated_) return {};
  gather_cracked(m);
  if (!root_) return {};
  return crack_centreline(frame_, connected_crack(m).cells);
}

// The grain-boundary faces in the crack's process zone: each rank finds
// those of its own rows, from the crack and the cracked cells rank 0 sends
// every rank, and rank 0 adds them up in rank order, which is the order of
// one process.
BoundaryMisorientation CrackTracker::process_zone_misorientation(const Model& m, const CellSet& in_crack) const {
  const CellSet cracked = broadcast_from_root(cracked_);
  const CellSet crack = broadcast_from_root(in_crack);
  const std::vector<BoundaryFace> mine =
      process_zone_faces(m.grid, m.subdomain.first_local(), m.subdomain.end_local(), m.grain, m.orientation_deg, frame_,
                         cracked, crack, m.context.horizon);
  std::vector<double> angle;
  std::vector<std::uint8_t> along;
  for (const auto& f : mine) {
    angle.push_back(f.misorientation_deg);
    along.push_back(f.cracked ? 1 : 0);
  }
  angle = gather_to_root(angle);
  along = gather_to_root(along);
  std::vector<BoundaryFace> all(angle.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = {angle[k], along[k] != 0};
  return mean_misorientation(all);
}

void CrackTracker::fill(CrackSummary& s, const Model& m) {
  // Each bond is seen from both ends, each end on the rank that owns it.
  std::size_t broken = 0, inter = 0;
  m.broken_bond_counts(broken, inter);
  broken = static_cast<std::size_t>(sum(static_cast<std::int64_t>(broken)));
  inter = static_cast<std::size_t>(sum(static_cast<std::int64_t>(inter)));
  Connected crack;
  BoundaryMisorientation b;
  if (initiated_) {
    gather_cracked(m);
    if (root_) crack = connected_crack(m);
    if (!m.grain.empty()) b = process_zone_misorientation(m, crack.cells);
  }
  if (!root_) return;
  s.initiated = initiation_time_ >= 0;
  s.initiation_time = initiation_time_;
  if (!rows_.empty()) {
    s.length = rows_.back().length;
    s.tip_x = rows_.back().tip_x;
    s.tip_y = rows_.back().tip_y;
  }
  if (s.initiated && !rows_.empty()) {
    // A crack that grew between two samples has grown for at least a step:
    // its speed is never 0 (issue 18, item 6).
    auto speed = [&](double len, double t_end) {
      const double span = std::max(t_end - initiation_time_, step_);
      return len > 0.0 && span > 0.0 ? len / span : 0.0;
    };
    // theory.md §10: the length at the end, or when the crack reaches the
    // boundary.
    double t_end = rows_.back().time, len = s.length;
    if (boundary_time_ >= 0) {
      t_end = boundary_time_;
      len = boundary_length_;
    }
    s.average_speed = speed(len, t_end);
    // The same, ended at the sample before cracks from two roots link up if
    // that comes first: after they join the length jumps, and the average
    // speed then depends on when the run stops.
    const bool linked_first = link_time_ >= 0 && (boundary_time_ < 0 || link_time_ <= boundary_time_);
    s.speed_before_link_up = linked_first ? speed(pre_link_length_, pre_link_time_) : s.average_speed;
  }
  s.link_up_time = link_time_;
  s.separate_pieces = separate_.count;
  if (s.initiated) {
    const Centreline line = crack_centreline(frame_, crack.cells);
    const std::vector<Vec2> roots = measured_from();
    double ref = 0.0;
    for (const auto& r : roots) ref += line.rows_along_y ? r.x : r.y;
    s.path_deviation = centreline_deviation(line, ref / static_cast<double>(roots.size()));
    if (b.zone_faces) s.boundary_misorientation_zone = b.zone_mean;
    if (b.cracked_faces) s.boundary_misorientation_cracked = b.cracked_mean;
  }
  s.broken_bonds = broken / 2;  // each bond is seen from both ends
  s.intergranular_fraction = broken ? static_cast<double>(inter) / static_cast<double>(broken) : 0.0;
}

void CrackTracker::agree_after_load() {
  const bool here = initiation_time_ >= 0;
  initiated_ = links_ ? links_->max_all(here ? 1.0 : 0.0) > 0.0 : here;
}

void CrackTracker::save(std::ostream& out) const {
  put(out, initiation_time_);
  put(out, boundary_time_);
  put(out, boundary_length_);
  put(out, first_point_);
  put(out, alive_seen_);
  put(out, last_time_);
  put(out, step_);
  put(out, link_time_);
  put(out, pre_link_time_);
  put(out, pre_link_length_);
  put(out, separate_);
  const std::size_t n = rows_.size();
  put(out, n);
  for (const auto& r : rows_) put(out, r);
}

void CrackTracker::load(std::istream& in) {
  get(in, initiation_time_);
  get(in, boundary_time_);
  get(in, boundary_length_);
  get(in, first_point_);
  get(in, alive_seen_);
  get(in, last_time_);
  get(in, step_);
  get(in, link_time_);
  get(in, pre_link_time_);
  get(in, pre_link_length_);
  get(in, separate_);
  std::size_t n = 0;
  get(in, n);
  rows_.resize(n);
  for (auto& r : rows_) get(in, r);
  initiated_ = initiation_time_ >= 0;
}

}  // namespace pdsim
