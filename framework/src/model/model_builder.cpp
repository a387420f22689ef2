#include "model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

std::unique_ptr<Model> Model::build(const Scene& scene, const Registry& registry, ModelNeeds needs,
                                    std::shared_ptr<const RankLinks> ranks) {
  return ModelBuilder(scene, registry, needs, std::move(ranks)).build();
}

ModelBuilder::ModelBuilder(const Scene& scene, const Registry& registry, ModelNeeds needs,
                           std::shared_ptr<const RankLinks> ranks)
    : scene_(scene), registry_(registry), needs_(needs), ranks_(std::move(ranks)), m_(std::make_unique<Model>()) {}

std::unique_ptr<Model> ModelBuilder::build() {
  m_->context = scene_.context();
  m_->body = Body::from_scene(scene_.root());
  m_->links = ranks_;
  create_plugins();
  build_lattice();
  m_->hidden_bonds = find_hidden_bonds(m_->body, m_->grid, m_->bonds.stencil, m_->points);
  assign_grains();
  apply_boundaries();
  mark_no_fail();
  find_precracks();
  compute_corrections();
  if (m_->damage)
    m_->damage->bind(*m_->material, m_->context.has_microstructure
                                        ? scene_.section("microstructure").real("grain_boundary_coefficient")
                                        : 1.0);
  build_bonds();
  if (m_->subdomain.split()) keep_owned_rows();
  // After the ghost rows are dropped: a rank lists its own points' bonds.
  if (m_->bonds.use_neighbour_list) build_neighbour_list();
  allocate_fields();
  make_blocks();
  m_->material->report(*m_, m_->warnings, m_->figures);
  return std::move(m_);
}

void ModelBuilder::create_plugins() {
  const SceneContext& ctx = m_->context;
  const Params corrections = scene_.section("corrections");
  m_->volume_correction = registry_.create<VolumeCorrection>(PluginKind::VolumeCorrection, corrections.string("volume"),
                                                             {corrections, ctx});
  m_->surface_correction = registry_.create<SurfaceCorrection>(PluginKind::SurfaceCorrection,
                                                               corrections.string("surface"), {corrections, ctx});
  const Params material = scene_.section("material");
  m_->material = registry_.create<Material>(PluginKind::Material, material.string("type"), {material, ctx});
  m_->density = m_->material->density();
  if (scene_.has("damage")) {
    const Params damage = scene_.section("damage");
    m_->damage = registry_.create<DamageModel>(PluginKind::Damage, damage.string("type"), {damage, ctx});
  }
  if (scene_.has("microstructure")) {
    const Params micro = scene_.section("microstructure");
    microstructure_ = registry_.create<Microstructure>(PluginKind::Microstructure, micro.string("type"), {micro, ctx});
  }
  m_->bonds.use_neighbour_list = scene_.section("lattice").string("kernel") == "neighbour_list";
  const std::string shallow = scene_.section("lattice").string("shallow_bonds");
  m_->bonds.shallow_layout = shallow == "pieces"   ? ShallowLayout::Pieces
                             : shallow == "arrays" ? ShallowLayout::Arrays
                                                   : ShallowLayout::Auto;
}

void ModelBuilder::build_lattice() {
  const SceneContext& ctx = m_->context;
  const double dx = ctx.spacing;
  Stencil stencil = make_stencil(dx, ctx.horizon, ctx.thickness, *m_->volume_correction);
  if (stencil.size() == 0) {
    scene_.section("lattice").fail("horizon_factor", "the family of a point is empty; increase the horizon factor");
  }
  stencil_size_ = static_cast<std::size_t>(stencil.size());

  layers_ = deepest_layers(scene_.boundaries());  // fictitious layers: the deepest request per side

  const Box box = m_->body.bounds();
  const double cells_x = (box.max.x - box.min.x) / dx, cells_y = (box.max.y - box.min.y) / dx;
  constexpr double kMaxCells = 2.0e9;
  if (!(cells_x * cells_y < kMaxCells)) {
    scene_.section("lattice").fail(
        "spacing", "the lattice would have " + format_sig(cells_x * cells_y, 3) + " cells; increase the spacing");
  }
  body_nx_ = std::max(1, static_cast<int>(std::ceil(cells_x - 1e-9)));
  body_ny_ = std::max(1, static_cast<int>(std::ceil(cells_y - 1e-9)));
  body_i0_ = layers_.left;
  const int nx = body_nx_ + layers_.left + layers_.right;
  const int ny = body_ny_ + layers_.bottom + layers_.top;
  const Vec2 origin{box.min.x + (0.5 - layers_.left) * dx, box.min.y + (0.5 - layers_.bottom) * dx};
  const Subdomain sd = split_rows(nx, ny, stencil.radius, origin, dx);
  m_->subdomain = sd;
  // Rows are this grid's own from here on: the body's first row lies below
  // a subdomain's grid when the subdomain starts above it.
  body_j0_ = layers_.bottom - sd.row0;
  m_->grid = Grid(nx, sd.rows, stencil.radius, dx, origin, sd.row0);
  Grid& g = m_->grid;
  stencil.lin.resize(stencil.size());
  for (int o = 0; o < stencil.size(); ++o) stencil.lin[o] = stencil.di[o] + stencil.dj[o] * g.stride();
  m_->bonds.stencil = std::move(stencil);

  const int i_last = body_i0_ + body_nx_ - 1, j_last = body_j0_ + body_ny_ - 1;
  // Whether cell (i, j) of the body's rows and columns is in the body; j may
  // be a row outside this grid (a subdomain's), its position is still exact.
  auto in_body = [&](int i, int j) {
    return i >= body_i0_ && i <= i_last && j >= body_j0_ && j <= j_last && m_->body.contains(g.position(i, j));
  };
  const int j_lo = std::max(body_j0_, 0), j_hi = std::min(j_last, g.ny() - 1);
  std::int64_t owned_material = 0;
  for (int j = j_lo; j <= j_hi; ++j) {
    for (int i = body_i0_; i <= i_last; ++i) {
      if (!in_body(i, j)) continue;
      g.set_kind(g.index(i, j), PointKind::Material);
      owned_material += j >= sd.first_local() && j < sd.end_local();
    }
  }
  if (sum_over_ranks(owned_material) == 0) {
    scene_.section("lattice").fail("spacing", "the body holds no lattice point; decrease the spacing");
  }
  // Layers outside an edge, on the rows (columns) where the body reaches it.
  for (int j = j_lo; j <= j_hi; ++j) {
    if (in_body(body_i0_, j)) {
      for (int i = 0; i < body_i0_; ++i) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
    if (in_body(i_last, j)) {
      for (int i = i_last + 1; i < nx; ++i) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
  }
  for (int i = body_i0_; i <= i_last; ++i) {
    if (in_body(i, body_j0_)) {
      for (int j = 0; j < std::min(body_j0_, g.ny()); ++j) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
    if (in_body(i, j_last)) {
      for (int j = std::max(j_last + 1, 0); j < g.ny(); ++j) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
  }
  m_->points = g.points();
  m_->sums = GlobalSum(sd.row0, sd.first_row, sd.end_row - sd.first_row);
  if (sd.split()) {
    const RankLinks& l = *m_->links;
    m_->sums.set_ranks(l.gather_all, l.max_all);
  }
}

void ModelBuilder::assign_grains() {
  const Grid& g = m_->grid;
  if (microstructure_) {
    MicrostructureInput in;
    in.points.reserve(m_->points.size());
    for (auto c : m_->points) in.points.push_back(g.position(c));
    in.bounds = m_->body.bounds();
    in.spacing = g.dx();
    in.horizon = m_->context.horizon;
    if (m_->subdomain.split()) {
      // The owned rows are one run of the row-major points.
      const auto first = std::find_if(m_->points.begin(), m_->points.end(), [&](std::ptrdiff_t c) { return owned(c); });
      const auto end = std::find_if(first, m_->points.end(), [&](std::ptrdiff_t c) { return !owned(c); });
      in.owned_first = static_cast<std::size_t>(first - m_->points.begin());
      in.owned_end = static_cast<std::size_t>(end - m_->points.begin());
      in.sum_over_ranks = [this](const std::vector<double>& mine) { return sum_over_ranks(mine); };
    }
    GrainMap map = microstructure_->generate(in);
    if (map.grain.size() != m_->points.size() || map.orientation_deg.empty()) {
      throw PluginError("microstructure plugin '" + scene_.section("microstructure").string("type") +
                        "' returned a grain map of the wrong size");
    }
    m_->grain.assign(g.cells(), 0);
    std::vector<double> mine(map.orientation_deg.size(), 0.0);  // material points per grain, owned ones
    for (std::size_t p = 0; p < m_->points.size(); ++p) {
      const int gr = map.grain[p];
      if (gr < 0 || static_cast<std::size_t>(gr) >= map.orientation_deg.size()) {
        throw PluginError("microstructure plugin returned grain " + std::to_string(gr) + " out of range");
      }
      m_->grain[m_->points[p]] = gr;
      if (g.kind(m_->points[p]) == PointKind::Material && owned(m_->points[p])) mine[gr] += 1.0;
    }
    std::vector<std::size_t> count;
    for (double n : sum_over_ranks(mine)) count.push_back(static_cast<std::size_t>(n));
    m_->orientation_deg = std::move(map.orientation_deg);
    m_->grain_seeds = std::move(map.seeds);
    // theory.md §9: a grain should hold more points than a horizon (pi m^2).
    const double per_horizon = std::numbers::pi * m_->context.horizon_factor * m_->context.horizon_factor;
    std::size_t small = 0, populated = 0, total = 0;
    for (auto n : count) {
      if (n > 0) ++populated;
      if (n > 0 && static_cast<double>(n) < per_horizon) ++small;
      total += n;
    }
    if (small > 0) {
      m_->warnings.push_back(std::to_string(small) + " of " + std::to_string(populated) +
                             " grains hold fewer points than a horizon (" + format_sig(per_horizon, 3) +
                             "); refine the lattice or use fewer grains (theory.md §9)");
    }
    m_->figures.push_back({"grains", static_cast<double>(populated)});
    m_->figures.push_back({"mean_points_per_grain", populated ? static_cast<double>(total) / populated : 0.0});
  } else {
    const Params material = scene_.section("material");
    // Reduced exactly (fmod), so an angle and its equivalent give identical runs.
    m_->orientation_deg = {material.has("orientation_deg") ? std::fmod(material.real("orientation_deg"), 360.0) : 0.0};
  }
  std::vector<double> rad;
  for (double d : m_->orientation_deg) rad.push_back(d * std::numbers::pi / 180.0);
  m_->material->set_grains(rad);
  m_->material->prepare(m_->bonds.stencil);
}

std::vector<std::ptrdiff_t> ModelBuilder::side_cells(Side side, int layers, bool fictitious) const {
  const Grid& g = m_->grid;
  std::vector<std::ptrdiff_t> out;
  const int i_last = body_i0_ + body_nx_ - 1, j_last = body_j0_ + body_ny_ - 1;
  auto take = [&](int i, int j) {
    if (!g.inside(i, j)) return;
    const auto c = g.index(i, j);
    if (g.kind(c) == (fictitious ? PointKind::Fictitious : PointKind::Material)) out.push_back(c);
  };
  const int n = fictitious ? layers : 1;
  for (int l = 0; l < n; ++l) {
    if (side == Side::Left || side == Side::Right) {
      const int i =
          side == Side::Left ? (fictitious ? body_i0_ - 1 - l : body_i0_) : (fictitious ? i_last + 1 + l : i_last);
      for (int j = body_j0_; j <= j_last; ++j) take(i, j);
    } else {
      const int j =
          side == Side::Bottom ? (fictitious ? body_j0_ - 1 - l : body_j0_) : (fictitious ? j_last + 1 + l : j_last);
      for (int i = body_i0_; i <= i_last; ++i) take(i, j);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void ModelBuilder::apply_boundaries() {
  const Grid& g = m_->grid;
  const double dx = g.dx();
  m_->constrained.assign(g.cells(), 0);
  bool any_traction = false;
  for (const auto& b : scene_.boundaries()) {
    BoundaryGroup grp;
    grp.name = b.name;
    grp.type = b.type;
    if (b.by_side()) {
      grp.side = b.at.side;
      grp.cells = side_cells(*b.at.side, b.layers, b.layers > 0);
    } else {
      const Box box = b.at.region;
      const double slack = 1e-9 * dx;
      const Box grown{{box.min.x - slack, box.min.y - slack}, {box.max.x + slack, box.max.y + slack}};
      for (auto c : m_->points) {
        if (grown.contains(g.position(c))) grp.cells.push_back(c);
      }
    }
    std::int64_t owned_cells = 0;
    for (auto c : grp.cells) owned_cells += owned(c);
    if (sum_over_ranks(owned_cells) == 0) {
      b.source.fail(b.by_side() ? "side" : "region", "boundary '" + grp.name + "' selects no points");
    }
    grp.traction = b.traction;
    grp.velocity = b.velocity;
    grp.ramp_time = b.ramp_time;
    grp.constrain_x = b.constrain_x;
    grp.constrain_y = b.constrain_y;
    if (grp.type == BoundaryType::Traction) {
      any_traction = true;
    } else {
      const unsigned char bits = (grp.constrain_x ? kConstrainX : 0) | (grp.constrain_y ? kConstrainY : 0);
      for (auto c : grp.cells) {
        if (m_->constrained[c] & bits) {
          b.source.fail("name", "boundary '" + grp.name +
                                    "' prescribes a component that another boundary already "
                                    "prescribes at point (" +
                                    format_sig(g.position(c).x) + ", " + format_sig(g.position(c).y) + ")");
        }
        m_->constrained[c] |= bits;
      }
    }
    m_->boundaries.push_back(std::move(grp));
  }
  if (any_traction) {
    m_->fields.bx.assign(g.cells(), 0.0);
    m_->fields.by.assign(g.cells(), 0.0);
  }
  (void)dx;
}

void ModelBuilder::mark_no_fail() {
  const auto& zones = scene_.no_fail_zones();
  if (zones.empty()) return;
  const Grid& g = m_->grid;
  const Box box = m_->body.bounds();
  m_->no_fail.assign(g.cells(), 0);
  for (const auto& z : zones) {
    std::size_t marked = 0;
    for (auto c : m_->points) {
      const Vec2 p = g.position(c);
      bool in = false;
      const double w = z.depth(m_->context.horizon);
      if (!z.at.side) {
        in = z.at.region.contains(p);
      } else {
        switch (*z.at.side) {
          case Side::Left: in = p.x < box.min.x + w; break;
          case Side::Right: in = p.x > box.max.x - w; break;
          case Side::Bottom: in = p.y < box.min.y + w; break;
          case Side::Top: in = p.y > box.max.y - w; break;
        }
      }
      if (in) {
        m_->no_fail[c] = 1;
        marked += owned(c);
      }
    }
    if (sum_over_ranks(static_cast<std::int64_t>(marked)) == 0)
      z.source.fail(z.at.side ? "side" : "region", "this no-fail region holds no points");
  }
}

void ModelBuilder::find_precracks() {
  const auto& cracks = m_->body.cracks();
  if (cracks.empty()) return;

  const Grid& g = m_->grid;
  const Stencil& st = m_->bonds.stencil;
  const double reach = (st.radius + 1) * g.dx();
  for (const auto& crack : cracks) {
    const Box box{{std::min(crack.from.x, crack.to.x) - reach, std::min(crack.from.y, crack.to.y) - reach},
                  {std::max(crack.from.x, crack.to.x) + reach, std::max(crack.from.y, crack.to.y) + reach}};
    for (auto k : m_->points) {
      const Vec2 xk = g.position(k);
      if (!box.contains(xk)) continue;
      for (int o = 0; o < st.size(); ++o) {
        const auto j = k + st.lin[o];
        if (!bond_exists(*m_, k, o)) continue;
        if (segments_intersect(xk, g.position(j), crack.from, crack.to)) {
          if (cracked_.insert(static_cast<std::uint64_t>(k) * stencil_size_ + o).second) {
            m_->precracked.push_back({k, o});
          }
        }
      }
    }
  }
  precracks_anywhere_ = sum_over_ranks(!cracked_.empty()) > 0;
}

void ModelBuilder::compute_corrections() {
  terms_ = m_->material->energy_terms();
  std::vector<double> rad;
  for (double d : m_->orientation_deg) rad.push_back(d * std::numbers::pi / 180.0);
  CorrectionInput in{m_->grid,
                     m_->bonds.stencil,
                     m_->grain.empty() ? nullptr : &m_->grain,
                     rad,
                     terms_,
                     m_->material->uses_dilatation(),
                     m_->material->dilatation_constant(),
                     m_->context.horizon,
                     m_->context.thickness,
                     {},
                     nullptr,
                     {}};
  const Material& material = *m_->material;
  in.bond_constant = [&material](double phi, double r, int gk, int gj, std::span<const double> G) {
    return material.bond_constant(phi, r, gk, gj, G);
  };
  std::vector<unsigned char> cut;
  if (!cracked_.empty()) {
    cut.assign(m_->grid.cells(), 0);
    for (const auto& [k, o] : m_->precracked) cut[k] = 1;
    in.cut = &cut;
    in.is_cut = [this](std::ptrdiff_t k, int o) { return is_cracked(k, o); };
  }
  if (!m_->hidden_bonds.empty()) in.hidden = &m_->hidden_bonds;
  factors_ = m_->surface_correction->compute(in);
  m_->bonds.weights = std::move(factors_.weights);
  report_fallbacks();
}

// theory.md §5.2: points where the moment solve fell back to the scalar rule
// are not exact for every strain; say how many, and where the worst one is.
void ModelBuilder::report_fallbacks() {
  const std::string name = scene_.section("corrections").string("surface");
  m_->correction_name = name;
  if (m_->bonds.weights.empty()) return;
  Vec2 at = m_->grid.position(factors_.worst_cell);
  if (m_->subdomain.split()) gather_fallbacks(at);
  m_->correction_fallback_points = factors_.fallback_points;
  m_->correction_fallback = std::move(factors_.fallback);
  if (factors_.fallback_points == 0) return;
  m_->warnings.push_back("surface correction '" + name + "': " + std::to_string(factors_.fallback_points) +
                         " points fell back towards the scalar rule (their energy is not exact for every strain; in "
                         "practice the points near convex corners); the worst, with a relative moment residual of " +
                         format_sig(factors_.worst_residual, 3) + ", is at (" + format_sig(at.x) + ", " +
                         format_sig(at.y) + ") (theory.md §5.2)");
}

void ModelBuilder::allocate_fields() {
  const std::size_t cells = m_->grid.cells();
  Fields& f = m_->fields;
  f.ux.assign(cells, 0.0);
  f.uy.assign(cells, 0.0);
  f.fx.assign(cells, 0.0);
  f.fy.assign(cells, 0.0);
  if (m_->material->uses_dilatation()) f.theta.assign(cells, 0.0);
  if (m_->bonds.weights.has_dilatation()) {
    for (auto& v : f.htheta) v.assign(cells, 0.0);
  }
  if (needs_.velocities) {
    f.vx.assign(cells, 0.0);
    f.vy.assign(cells, 0.0);
  }
  // Traction loads: body force traction / dx on their points (theory.md §8).
  if (!f.bx.empty()) {
    for (const auto& b : m_->boundaries) {
      if (b.type != BoundaryType::Traction) continue;
      for (auto c : b.cells) {
        f.bx[c] += b.traction.x / m_->grid.dx();
        f.by[c] += b.traction.y / m_->grid.dx();
      }
    }
  }
}

void ModelBuilder::make_blocks() {
  // About 1024 points per block (some 10^5 bond visits): enough work to
  // hide the per-block virtual call, and enough blocks (60 on the s43
  // benchmark lattice) that dynamic scheduling balances two or more
  // threads.  The blocks never change a result: each point sums its own
  // bonds in stencil order whichever thread runs its block.
  constexpr std::size_t kPointsPerBlock = 1024;
  std::vector<Block>& blocks = m_->blocks_;
  const BondSystem& B = m_->bonds;
  if (B.use_neighbour_list) {
    for (std::size_t p = 0; p < B.list.point.size(); p += 512)
      blocks.push_back({p, std::min(p + 512, B.list.point.size())});
    return;
  }
  std::size_t begin = 0, points = 0;
  for (std::size_t s = 0; s < B.segments.size(); ++s) {
    points += B.segments[s].length;
    if (points >= kPointsPerBlock) {
      blocks.push_back({begin, s + 1});
      begin = s + 1;
      points = 0;
    }
  }
  if (begin < B.segments.size()) blocks.push_back({begin, B.segments.size()});
}

}  // namespace pdsim
