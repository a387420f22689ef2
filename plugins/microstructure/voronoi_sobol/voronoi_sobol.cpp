// voronoi_sobol: a Voronoi polycrystal whose seeds come from the Sobol
// sequence (theory.md §9; the paper's "Sobel", errata E8).
//
// Seeds.  Boost.Random's 2D Sobol engine gives points u in [0,1)^2 that fill
// the body's bounding box: x = min + u * (max - min).  The user seed moves
// the whole set by a Cranley-Patterson rotation, u' = frac(u + U), with U a
// uniform random shift drawn from the seed.  We rotate rather than skip a
// seeded number of points because
//   - a rotation is a bijection of the torus, so it keeps the sequence's
//     low discrepancy (its wrap-around discrepancy exactly), for every seed;
//   - two seeds give sets with no point in common, while skipping k or k'
//     points gives sets that share most of their points when N > |k - k'|;
//   - the plain sequence starts at (0.5, 0.5), (0.75, 0.25), ...: always the
//     same seeds on the same diagonal; rotation moves them.
// The rotation is exact: the engine returns 64-bit fixed-point fractions,
// and unsigned addition wraps modulo 2^64, which is frac() on that grid.
//
// Seeds outside the body are skipped: the next Sobol point is taken instead,
// so the accepted seeds are the sequence restricted to the body (rejection
// sampling, which keeps the seeds quasi-uniform over the body's shape).  "In
// the body" is judged on the lattice the grains are for: a seed is inside
// when the lattice cell that holds it has a body point (the nearest input
// point inside `bounds`, within half a spacing along x and y).  A seed in a
// notch or hole, or in a corner of the box that the shape leaves out, is
// skipped.  A seed can still end up owning no body point (another seed
// nearer to every point of its cell); such seeds are dropped and replaced by
// the next accepted Sobol points until every one of the `grains` grains holds
// at least one body point.  So exactly `grains` grains exist in the body, or
// the plugin stops with a message saying why it cannot.
//
// Points.  Every input point, the fictitious layers outside the body
// included, belongs to its nearest seed (squared Euclidean distance), found
// through a nanoflann k-d tree over the seeds: O(P log N), not O(P N).
//
// Orientations.  Uniform in [lo, hi) deg, one per grain in seed order, from
// std::mt19937_64 seeded through std::seed_seq (both fully specified by the
// C++ standard) and converted to doubles here (the standard distributions
// are implementation-defined).  Everything is sequential, so the same scene
// and seed give bitwise identical grain maps and orientations on every run.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <boost/random/sobol.hpp>
#include <nanoflann.hpp>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

// A 64-bit fixed-point fraction as a double in [0, 1): its top 53 bits.
double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1p-53;
}

// std::mt19937_64 for one purpose of one user seed.  The tag separates the
// streams (shift, orientations), so changing how many numbers one of them
// draws never changes the other.
std::mt19937_64 seeded_generator(std::uint64_t seed, std::uint32_t tag) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), tag};
  return std::mt19937_64(seq);
}

// nanoflann's dataset adaptor over a vector of points.
struct PointCloud {
  const std::vector<Vec2>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return dim == 0 ? (*points)[i].x : (*points)[i].y; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;  // let nanoflann compute it
  }
};

// Nearest neighbour among a fixed set of points (built once, queried often).
class NearestIndex {
 public:
  explicit NearestIndex(const std::vector<Vec2>& points)
      : cloud_{&points}, tree_(2, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
  // Index of the nearest point; its squared distance in d2.
  std::uint32_t nearest(Vec2 q, double& d2) const {
    const double query[2] = {q.x, q.y};
    std::uint32_t index = 0;
    d2 = 0.0;
    tree_.knnSearch(query, 1, &index, &d2);
    return index;
  }

 private:
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 2,
                                                   std::uint32_t>;
  PointCloud cloud_;  // before tree_: the tree keeps a reference to it
  Tree tree_;
};

// The rotated 2D Sobol sequence, as fractions of the unit square.
class RotatedSobol {
 public:
  explicit RotatedSobol(std::uint64_t seed) : sobol_(2) {
    auto g = seeded_generator(seed, 1);
    shift_x_ = g();
    shift_y_ = g();
  }
  Vec2 next() {
    const std::uint64_t x = sobol_();
    const std::uint64_t y = sobol_();
    return {unit_interval(x + shift_x_), unit_interval(y + shift_y_)};  // wraps modulo 2^64: frac(u + U)
  }

 private:
  boost::random::sobol sobol_;
  std::uint64_t shift_x_ = 0, shift_y_ = 0;
};

class VoronoiSobol final : public Microstructure {
 public:
  explicit VoronoiSobol(const PluginArgs& args)
      : grains_(static_cast<std::size_t>(args.params.integer("grains"))),
        seed_(static_cast<std::uint64_t>(args.params.integer("seed"))),
        grains_where_(args.params.where("grains").str() + ": key '" + args.params.key_path("grains") + "': ") {
    const auto range = args.params.reals("orientation_range_deg");
    lo_ = range[0];
    hi_ = range[1];
  }

  GrainMap generate(const MicrostructureInput& in) const override {
    // Body points: the input points inside the body's bounds (the
    // fictitious layers lie outside them).  On several ranks each rank
    // judges seeds by the body points it owns, and the ranks add their
    // counts (MicrostructureInput::sum_over_ranks): every rank keeps the
    // seeds one process keeps.
    std::vector<Vec2> body;
    for (std::size_t k = 0; k < in.owned_count(); ++k) {
      if (in.bounds.contains(in.owned(k))) body.push_back(in.owned(k));
    }
    const auto body_points = static_cast<std::size_t>(in.summed({static_cast<double>(body.size())})[0]);
    if (body_points < grains_) {
      throw InputError(
          grains_where_ + std::to_string(grains_) + " grains need at least as many body points, the " + "lattice has " +
          std::to_string(body_points) +
          "; use fewer grains or a finer lattice (theory.md §9 asks for more than pi m^2 points per grain)");
    }
    const NearestIndex body_index(body);
    const double half = 0.5 * in.spacing * (1.0 + 1e-9);
    // A seed in the cell of one rank's body point is in the body: the
    // nearest body point of the whole lattice is that one.
    auto in_body = [&](Vec2 s) {
      if (!(in.spacing > 0.0)) return in.bounds.contains(s);
      if (body.empty()) return false;
      double d2 = 0.0;
      const Vec2 q = body[body_index.nearest(s, d2)];
      return std::abs(s.x - q.x) <= half && std::abs(s.y - q.y) <= half;
    };

    RotatedSobol sobol(seed_);
    const Vec2 lo = in.bounds.min, size = in.bounds.max - in.bounds.min;
    // Bounds on the work: a body that fills 1/64 of its box, or a lattice
    // so coarse that seeds keep losing their cells, is reported, not looped on.
    const std::size_t max_candidates = 64 * grains_ + 4096;
    constexpr int kMaxRounds = 200;
    std::size_t candidates = 0;
    // Candidates are judged in batches, one sum over ranks a batch; they
    // are taken in the sequence's order, as if judged one at a time.
    std::vector<Vec2> drawn;
    std::vector<double> inside;  // per drawn candidate: the ranks that hold its cell
    std::size_t next = 0;        // the first drawn candidate not taken
    auto next_seed = [&]() {
      while (candidates < max_candidates) {
        if (next == drawn.size()) {
          const std::size_t n = std::min(std::max<std::size_t>(grains_, 64), max_candidates - candidates);
          drawn.clear();
          std::vector<double> mine;
          for (std::size_t k = 0; k < n; ++k) {
            const Vec2 u = sobol.next();
            drawn.push_back({lo.x + u.x * size.x, lo.y + u.y * size.y});
            mine.push_back(in_body(drawn.back()) ? 1.0 : 0.0);
          }
          inside = in.summed(std::move(mine));
          next = 0;
        }
        ++candidates;
        const std::size_t k = next++;
        if (inside[k] > 0.0) return drawn[k];
      }
      throw InputError(grains_where_ + "could not place " + std::to_string(grains_) + " grain seeds inside the body " +
                       "within " + std::to_string(max_candidates) + " Sobol points; the body fills too little of " +
                       "its bounding box for this many grains");
    };

    GrainMap map;
    std::vector<Vec2>& seeds = map.seeds;
    while (seeds.size() < grains_) seeds.push_back(next_seed());
    // Drop seeds that own no body point, refill from the sequence, repeat.
    for (int round = 0;; ++round) {
      const NearestIndex seed_index(seeds);
      std::vector<double> mine(seeds.size(), 0.0);
      for (const Vec2& p : body) {
        double d2 = 0.0;
        mine[seed_index.nearest(p, d2)] += 1.0;
      }
      const std::vector<double> owned = in.summed(std::move(mine));
      std::vector<Vec2> kept;
      kept.reserve(grains_);
      for (std::size_t s = 0; s < seeds.size(); ++s) {
        if (owned[s] > 0.0) kept.push_back(seeds[s]);
      }
      if (kept.size() == grains_) break;
      if (round + 1 == kMaxRounds) {
        throw InputError(grains_where_ + "after " + std::to_string(kMaxRounds) + " rounds, " +
                         std::to_string(grains_ - kept.size()) + " of " + std::to_string(grains_) +
                         " grains still hold no lattice point; the lattice is too coarse for this many grains (" +
                         format_sig(static_cast<double>(body_points) / static_cast<double>(grains_), 3) +
                         " points per grain; theory.md §9 asks for more than pi m^2)");
      }
      seeds = std::move(kept);
      while (seeds.size() < grains_) seeds.push_back(next_seed());
    }

    const NearestIndex seed_index(seeds);
    map.grain.reserve(in.points.size());
    for (const Vec2& p : in.points) {
      double d2 = 0.0;
      map.grain.push_back(static_cast<int>(seed_index.nearest(p, d2)));
    }

    auto g = seeded_generator(seed_, 2);
    map.orientation_deg.reserve(grains_);
    for (std::size_t k = 0; k < grains_; ++k) map.orientation_deg.push_back(lo_ + (hi_ - lo_) * unit_interval(g()));
    return map;
  }

 private:
  std::size_t grains_;
  std::uint64_t seed_;
  std::string grains_where_;  // "file:line:col: key 'microstructure.grains': "
  double lo_ = 0.0, hi_ = 90.0;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Microstructure;
  d.name = "voronoi_sobol";
  d.description = "Voronoi grains around Sobol-sequence seeds, uniform random orientations (theory.md §9)";
  d.schema.integer("grains").with_unit("1").at_least(1).make_required().with_doc(
      "number of grains; each one holds at least one point of the body");
  // Default [0, 90]: a cubic crystal repeats every 90 deg, so this range
  // covers every distinct in-plane orientation once (an untextured
  // polycrystal).  The paper also uses [-45, 45] and [-10, 10] (theory.md §11).
  d.schema.real_list("orientation_range_deg")
      .with_unit("deg")
      .with_length(2)
      .with_default(std::vector<double>{0.0, 90.0})
      .with_doc("[lo, hi]: grain orientations gamma uniform in [lo, hi)");
  d.schema.integer("seed")
      .with_unit("1")
      .at_least(0)
      .with_default(std::int64_t{1})
      .with_doc(
          "random seed: rotates the Sobol seeds (Cranley-Patterson) and draws the orientations; same seed, same "
          "grains");
  d.check = [](const PluginArgs& a, Diagnostics& diag) {
    const auto range = a.params.reals("orientation_range_deg");
    if (range.size() == 2 && !(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1])) {
      std::string message = "the range [";
      message.append(format_sig(range[0])).append(", ").append(format_sig(range[1]));
      message.append("] must be finite with lo <= hi");
      a.params.error(diag, "orientation_range_deg", message);
    }
  };
  d.create = [](const PluginArgs& a) { return std::make_unique<VoronoiSobol>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
