// layers: grains as parallel bands (stripes) across the body, the simplest
// microstructure with a grain boundary in a known place.  Two bands make a
// bicrystal, more make a laminate; the orientations are cycled over the
// bands, so [0, 45] with count = 4 gives 0 / 45 / 0 / 45.  It plugs into the
// same theory.md §9 machinery as the Voronoi generator: every band is one grain,
// bonds between two bands are grain-boundary bonds (their critical stretch is
// beta * s0, theory.md §6 eq. 29), and the framework warns when a band holds fewer
// points than a horizon (theory.md §9's pi m^2 guidance).
//
// This plugin is the worked example of docs/writing-a-plugin.md.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

// Coordinate of p along the band normal.
double along(Vec2 p, bool normal_x) {
  return normal_x ? p.x : p.y;
}

class Layers final : public Microstructure {
 public:
  explicit Layers(const PluginArgs& args)
      : params_(args.params),
        normal_x_(args.params.string("direction") == "x"),
        count_(static_cast<int>(args.params.integer("count"))),
        orientations_(args.params.reals("orientation_deg")) {
    if (args.params.has("interfaces")) interfaces_ = args.params.reals("interfaces");
  }

  GrainMap generate(const MicrostructureInput& in) const override {
    const double lo = along(in.bounds.min, normal_x_), hi = along(in.bounds.max, normal_x_);
    // Band b spans [cut[b], cut[b+1]); equal widths unless interfaces are given.
    std::vector<double> cut{lo};
    if (interfaces_.empty()) {
      for (int b = 1; b < count_; ++b) cut.push_back(lo + (hi - lo) * b / count_);
    } else {
      for (double x : interfaces_) {
        if (!(x > lo && x < hi)) {
          std::string msg = "interface ";
          msg.append(format_sig(x, 6)).append(" m lies outside the body, which spans [").append(format_sig(lo, 6));
          msg.append(", ").append(format_sig(hi, 6)).append("] m along ").append(normal_x_ ? "x" : "y");
          msg.append("; its band would hold no point");
          params_.fail("interfaces", msg);
        }
        cut.push_back(x);
      }
    }

    const int bands = static_cast<int>(cut.size());

    GrainMap map;
    map.grain.reserve(in.points.size());
    for (const Vec2& p : in.points) {
      // The first cut above the point closes its band.  A point exactly on a
      // cut joins the upper band; points outside the body (fictitious
      // layers) join the nearest band, so a clamp keeps the grain next to it.
      const double t = along(p, normal_x_);
      const auto above = std::upper_bound(cut.begin() + 1, cut.end(), t);
      map.grain.push_back(static_cast<int>(above - (cut.begin() + 1)));
    }
    // Orientations cycle over the bands (theory.md §9: one orientation per grain).
    for (int b = 0; b < bands; ++b) {
      map.orientation_deg.push_back(orientations_[static_cast<std::size_t>(b) % orientations_.size()]);
    }
    // Seeds, for reports: the centre of each band, halfway across the body.
    cut.push_back(hi);
    const double mid = 0.5 * (along(in.bounds.min, !normal_x_) + along(in.bounds.max, !normal_x_));
    for (int b = 0; b < bands; ++b) {
      const double c = 0.5 * (cut[b] + cut[b + 1]);
      map.seeds.push_back(normal_x_ ? Vec2{c, mid} : Vec2{mid, c});
    }
    return map;
  }

 private:
  Params params_;  // for located messages from generate()
  bool normal_x_;
  int count_;
  std::vector<double> orientations_;
  std::vector<double> interfaces_;
};

// Rules across keys that a schema cannot state; they run in `pdsim check`.
void check(const PluginArgs& args, Diagnostics& diag) {
  const Params& p = args.params;
  if (p.reals("orientation_deg").empty()) {
    p.error(diag, "orientation_deg", "give at least one orientation");
  }
  if (!p.has("interfaces")) return;
  const std::vector<double> cuts = p.reals("interfaces");
  const auto count = p.integer("count");
  if (static_cast<std::int64_t>(cuts.size()) + 1 != count) {
    const std::string bands = std::to_string(cuts.size() + 1);
    std::string msg = "count = ";
    msg.append(std::to_string(count)).append(" bands, but the ").append(std::to_string(cuts.size()));
    msg.append(" interfaces make ").append(bands).append("; set count = ").append(bands);
    msg.append(" or remove interfaces for bands of equal width");
    p.error(diag, "count", msg);
  }
  if (!std::is_sorted(cuts.begin(), cuts.end()) || std::adjacent_find(cuts.begin(), cuts.end()) != cuts.end()) {
    p.error(diag, "interfaces", "the interfaces must be strictly increasing");
  }
}

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Microstructure;
  d.name = "layers";
  d.description = "grains as parallel bands across the body: bicrystals and laminates (theory.md §9)";
  Schema& s = d.schema;
  s.string("direction")
      .one_of({"x", "y"})
      .with_default(std::string("x"))
      .with_doc("normal of the bands: \"x\" stacks them along x (grain boundaries are vertical lines)");
  s.integer("count")
      .at_least(1)
      .at_most(100000)
      .with_default(std::int64_t{2})
      .with_doc("number of bands (grains); 2 is a bicrystal");
  s.real_list("orientation_deg")
      .with_unit("deg")
      .make_required()
      .with_doc("crystal orientations, cycled over the bands from the lowest coordinate up");
  s.real_list("interfaces")
      .with_unit("m")
      .with_doc("positions of the band boundaries along the normal, increasing (default: bands of equal width)");
  d.check = check;
  d.create = [](const PluginArgs& a) { return std::make_unique<Layers>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
