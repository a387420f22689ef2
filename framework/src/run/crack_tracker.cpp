#include "pdsim/run/crack_tracker.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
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

// The initial damage zone of theory.md §10: points cracked at t = 0, or within dx
// of a notch surface.  A pre-crack is read as a notch of zero width whose
// two faces are the segment, so points within dx of a pre-crack segment
// (its tip included) belong to the zone as well: beside a pre-crack the
// damage index starts just under the threshold (about 0.39 at m = 3), and a
// few bonds breaking near the free edge would otherwise count as an
// initiation at the crack mouth instead of at its tip.
CrackTracker::CrackTracker(const Model& m, double threshold) : threshold_(threshold), lattice_(m) {
  refresh(m);
  alive_seen_ = static_cast<std::size_t>(lattice_.sum(static_cast<std::int64_t>(alive_bonds(m))));
  if (!lattice_.here()) return;
  const Grid& g = lattice_.grid();
  const std::vector<std::ptrdiff_t>& points = lattice_.points();
  const double reach = g.dx() * (1.0 + 1e-9);
  initial_zone_.assign(g.cells(), 0);
  for (auto c : points) {
    const Vec2 p = g.position(c);
    bool zone = cracked_[c] || m.body.distance_to_cutouts(p) <= reach;
    for (const auto& crack : m.body.cracks()) zone = zone || distance_to_segment(p, crack.from, crack.to) <= reach;
    if (zone) initial_zone_[c] = 1;
  }
  // Cells within 1.5 dx (the 8 neighbours) of a point of the zone, whatever
  // the damage of that point: a crack that starts there (at the corner of
  // a square notch, say) is connected to the notch from its first step.
  near_zone_.assign(g.cells(), 0);
  for (auto c : points) {
    if (!initial_zone_[c]) continue;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const auto n = c + di + dj * g.stride();
        if (g.exists(n)) near_zone_[n] = 1;
      }
    }
  }
  for (const auto& crack : m.body.cracks()) origins_.push_back(crack.to);
  for (const auto& cut : m.body.cutouts()) origins_.push_back(cut.shape->root());
  // Anchors: a point of the zone belongs to the pre-crack or cut-out it
  // lies at (roots in the order of origins_), and so does a point within
  // 1.5 dx of a root.  Cracks touching two anchors' roots have linked.
  anchor_.assign(g.cells(), -1);
  const std::size_t ncracks = m.body.cracks().size();
  for (auto c : points) {
    const Vec2 p = g.position(c);
    for (std::size_t r = 0; r < origins_.size() && anchor_[c] < 0; ++r) {
      const bool at_feature =
          initial_zone_[c] &&
          (r < ncracks ? distance_to_segment(p, m.body.cracks()[r].from, m.body.cracks()[r].to) <= reach
                       : m.body.cutouts()[r - ncracks].shape->distance_to_boundary(p) <= reach);
      if (at_feature || norm(p - origins_[r]) <= 1.5 * g.dx()) anchor_[c] = static_cast<int>(r);
    }
  }
}

void CrackTracker::refresh(const Model& m) {
  const auto phi = m.damage_index();
  std::vector<unsigned char> mine(m.grid.cells(), 0);
  for (auto c : m.points) mine[c] = phi[c] >= threshold_;
  cracked_ = lattice_.per_cell(std::move(mine));
}

void CrackTracker::find_initiation(double t) {
  if (initiated_) return;
  if (lattice_.here()) {
    const Grid& g = lattice_.grid();
    for (auto c : lattice_.points()) {
      if (cracked_[c] && !initial_zone_[c] && g.kind(c) == PointKind::Material) {
        first_point_ = g.position(c);
        initiation_time_ = t;
        break;
      }
    }
  }
  initiated_ = lattice_.agree(initiation_time_ >= 0);
}

void CrackTracker::watch(const Model& m, double t) {
  if (t > last_time_) step_ = t - last_time_;
  last_time_ = t;
  if (initiated_) return;  // the samples follow the crack from here
  const auto alive = static_cast<std::size_t>(lattice_.sum(static_cast<std::int64_t>(alive_bonds(m))));
  if (alive == alive_seen_) return;
  alive_seen_ = alive;
  refresh(m);
  find_initiation(t);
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
  const Grid& g = lattice_.grid();
  const std::vector<std::ptrdiff_t>& points = lattice_.points();
  const std::vector<Vec2> roots = measured_from();
  Connected out;
  out.cells.assign(g.cells(), 0);
  out.tip = {std::nan(""), std::nan("")};
  std::vector<unsigned char>& seen = out.cells;
  std::vector<std::ptrdiff_t> stack;
  for (auto c : points) {
    if (!cracked_[c]) continue;
    bool seed = near_zone_[c];
    for (const auto& r : roots) seed = seed || norm(g.position(c) - r) <= 1.5 * g.dx();
    if (seed) {
      seen[c] = 1;
      stack.push_back(c);
    }
  }
  if (stack.empty() && origins_.empty()) {
    for (auto c : points) {
      if (cracked_[c] && norm(g.position(c) - first_point_) < 0.5 * g.dx()) {
        seen[c] = 1;
        stack.push_back(c);
      }
    }
  }
  const Shape& outer = m.body.outer();
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    const Vec2 p = g.position(c);
    if (!initial_zone_[c]) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& r : roots) d = std::min(d, norm(p - r));
      if (d > out.length) {
        out.length = d;
        out.tip = p;
      }
      if (outer.distance_to_boundary(p) <= 1.5 * g.dx()) out.reached_boundary = true;
    }
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const auto n = c + di + dj * g.stride();
        if ((di || dj) && !seen[n] && g.exists(n) && cracked_[n]) {
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  // Only the connected points outside the zone are the crack.
  for (std::size_t c = 0; c < seen.size(); ++c) seen[c] = seen[c] && !initial_zone_[c];
  return out;
}

// Link-up and separate pieces on this sample (crack_analysis.hpp).
void CrackTracker::observe_pieces(double t) {
  const Grid& g = lattice_.grid();
  const CrackPieces pieces = crack_pieces(g, cracked_);
  const auto roots = roots_of_pieces(g, pieces, anchor_);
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
  separate_ = separate_pieces(g, pieces, roots, near_zone_, 2.0 * g.dx());
}

void CrackTracker::observe(const Model& m, double t) {
  refresh(m);
  find_initiation(t);
  if (!lattice_.here()) return;
  if (initiation_time_ < 0) {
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
  refresh(m);
  if (!lattice_.here()) return {};
  return crack_centreline(lattice_.grid(), connected_crack(m).cells);
}

void CrackTracker::fill(CrackSummary& s, const Model& m) {
  // Each bond is seen from both ends, each end on the rank that owns it.
  std::size_t broken = 0, inter = 0;
  m.broken_bond_counts(broken, inter);
  broken = static_cast<std::size_t>(lattice_.sum(static_cast<std::int64_t>(broken)));
  inter = static_cast<std::size_t>(lattice_.sum(static_cast<std::int64_t>(inter)));
  std::vector<int> gathered_grains;
  if (initiated_) {
    refresh(m);
    if (m.subdomain.split() && !m.grain.empty()) gathered_grains = lattice_.per_cell(m.grain);
  }
  const std::vector<int>& grain = m.subdomain.split() ? gathered_grains : m.grain;
  if (!lattice_.here()) return;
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
    const Connected crack = connected_crack(m);
    const Centreline line = crack_centreline(lattice_.grid(), crack.cells);
    const std::vector<Vec2> roots = measured_from();
    double ref = 0.0;
    for (const auto& r : roots) ref += line.rows_along_y ? r.x : r.y;
    s.path_deviation = centreline_deviation(line, ref / static_cast<double>(roots.size()));
    const auto b =
        boundary_misorientation(lattice_.grid(), grain, m.orientation_deg, cracked_, crack.cells, m.context.horizon);
    if (b.zone_faces) s.boundary_misorientation_zone = b.zone_mean;
    if (b.cracked_faces) s.boundary_misorientation_cracked = b.cracked_mean;
  }
  s.broken_bonds = broken / 2;  // each bond is seen from both ends
  s.intergranular_fraction = broken ? static_cast<double>(inter) / static_cast<double>(broken) : 0.0;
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
