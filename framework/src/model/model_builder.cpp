#include "model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A bond exists when its neighbour does and the visibility rule keeps it
// (docs/theory.md §4): a hidden bond is treated as a missing neighbour.
bool bond_exists(const Model& m, std::ptrdiff_t k, int o) {
  return m.grid.exists(k + m.bonds.stencil.lin[o]) && m.hidden_bonds.visible(k, o);
}

}  // namespace

std::unique_ptr<Model> Model::build(const Scene& scene, const Registry& registry, ModelNeeds needs) {
  return ModelBuilder(scene, registry, needs).build();
}

ModelBuilder::ModelBuilder(const Scene& scene, const Registry& registry, ModelNeeds needs)
    : scene_(scene), registry_(registry), needs_(needs), m_(std::make_unique<Model>()) {}

std::unique_ptr<Model> ModelBuilder::build() {
  m_->context = scene_.context();
  m_->body = Body::from_scene(scene_.root());
  create_plugins();
  build_lattice();
  m_->hidden_bonds = find_hidden_bonds(m_->body, m_->grid, m_->bonds.stencil, m_->points);
  assign_grains();
  apply_boundaries();
  mark_no_fail();
  find_precracks();
  compute_corrections();
  if (m_->damage) m_->damage->bind(*m_->material, m_->context.has_microstructure
                                                      ? scene_.section("microstructure").real("grain_boundary_coefficient")
                                                      : 1.0);
  build_bonds();
  if (m_->bonds.use_neighbour_list) build_neighbour_list();
  allocate_fields();
  make_blocks();
  m_->material->report(*m_, m_->warnings, m_->figures);
  return std::move(m_);
}

void ModelBuilder::create_plugins() {
  const SceneContext& ctx = m_->context;
  const Params corrections = scene_.section("corrections");
  m_->volume_correction = registry_.create<VolumeCorrection>(PluginKind::VolumeCorrection,
                                                             corrections.string("volume"), {corrections, ctx});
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
    scene_.section("lattice").fail("spacing", "the lattice would have " + format_sig(cells_x * cells_y, 3) +
                                                  " cells; increase the spacing");
  }
  body_nx_ = std::max(1, static_cast<int>(std::ceil(cells_x - 1e-9)));
  body_ny_ = std::max(1, static_cast<int>(std::ceil(cells_y - 1e-9)));
  body_i0_ = layers_.left;
  body_j0_ = layers_.bottom;
  const int nx = body_nx_ + layers_.left + layers_.right;
  const int ny = body_ny_ + layers_.bottom + layers_.top;
  const Vec2 origin{box.min.x + (0.5 - layers_.left) * dx, box.min.y + (0.5 - layers_.bottom) * dx};
  m_->grid = Grid(nx, ny, stencil.radius, dx, origin);
  Grid& g = m_->grid;
  stencil.lin.resize(stencil.size());
  for (int o = 0; o < stencil.size(); ++o) stencil.lin[o] = stencil.di[o] + stencil.dj[o] * g.stride();
  m_->bonds.stencil = std::move(stencil);

  for (int j = body_j0_; j < body_j0_ + body_ny_; ++j) {
    for (int i = body_i0_; i < body_i0_ + body_nx_; ++i) {
      if (m_->body.contains(g.position(i, j))) g.set_kind(g.index(i, j), PointKind::Material);
    }
  }
  if (g.count(PointKind::Material) == 0) {
    scene_.section("lattice").fail("spacing", "the body holds no lattice point; decrease the spacing");
  }
  // Layers outside an edge, on the rows (columns) where the body reaches it.
  const int i_last = body_i0_ + body_nx_ - 1, j_last = body_j0_ + body_ny_ - 1;
  for (int j = body_j0_; j <= j_last; ++j) {
    if (g.kind(g.index(body_i0_, j)) == PointKind::Material) {
      for (int i = 0; i < body_i0_; ++i) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
    if (g.kind(g.index(i_last, j)) == PointKind::Material) {
      for (int i = i_last + 1; i < nx; ++i) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
  }
  for (int i = body_i0_; i <= i_last; ++i) {
    if (g.kind(g.index(i, body_j0_)) == PointKind::Material) {
      for (int j = 0; j < body_j0_; ++j) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
    if (g.kind(g.index(i, j_last)) == PointKind::Material) {
      for (int j = j_last + 1; j < ny; ++j) g.set_kind(g.index(i, j), PointKind::Fictitious);
    }
  }
  m_->points = g.points();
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
    GrainMap map = microstructure_->generate(in);
    if (map.grain.size() != m_->points.size() || map.orientation_deg.empty()) {
      throw PluginError("microstructure plugin '" + scene_.section("microstructure").string("type") +
                        "' returned a grain map of the wrong size");
    }
    m_->grain.assign(g.cells(), 0);
    std::vector<std::size_t> count(map.orientation_deg.size(), 0);
    for (std::size_t p = 0; p < m_->points.size(); ++p) {
      const int gr = map.grain[p];
      if (gr < 0 || static_cast<std::size_t>(gr) >= map.orientation_deg.size()) {
        throw PluginError("microstructure plugin returned grain " + std::to_string(gr) + " out of range");
      }
      m_->grain[m_->points[p]] = gr;
      if (g.kind(m_->points[p]) == PointKind::Material) ++count[gr];
    }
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
      const int i = side == Side::Left ? (fictitious ? body_i0_ - 1 - l : body_i0_) : (fictitious ? i_last + 1 + l : i_last);
      for (int j = body_j0_; j <= j_last; ++j) take(i, j);
    } else {
      const int j = side == Side::Bottom ? (fictitious ? body_j0_ - 1 - l : body_j0_) : (fictitious ? j_last + 1 + l : j_last);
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
    if (grp.cells.empty()) {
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
          b.source.fail("name", "boundary '" + grp.name + "' prescribes a component that another boundary already "
                                "prescribes at point (" + format_sig(g.position(c).x) + ", " + format_sig(g.position(c).y) + ")");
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
      const double w = z.width;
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
        ++marked;
      }
    }
    if (marked == 0) z.source.fail(z.at.side ? "side" : "region", "this no-fail region holds no points");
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
  in.bond_constant = [&material](double phi, int gk, int gj, const double* G) {
    return material.bond_constant(phi, gk, gj, G);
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
  m_->correction_fallback_points = factors_.fallback_points;
  m_->correction_fallback = std::move(factors_.fallback);
  if (factors_.fallback_points == 0) return;
  const Vec2 at = m_->grid.position(factors_.worst_cell);
  m_->warnings.push_back("surface correction '" + name + "': " + std::to_string(factors_.fallback_points) +
                         " points fell back towards the scalar rule (their energy is not exact for every strain; in "
                         "practice the points near convex corners); the worst, with a relative moment residual of " +
                         format_sig(factors_.worst_residual, 3) + ", is at (" + format_sig(at.x) + ", " +
                         format_sig(at.y) + ") (theory.md §5.2)");
}

ModelBuilder::BondCoefs ModelBuilder::bond_coefs(std::ptrdiff_t k, int o) const {
  const Stencil& st = m_->bonds.stencil;
  const std::ptrdiff_t j = k + st.lin[o];
  const int oc = st.canonical[o];  // both ends of a bond use the same direction: bitwise symmetric
  const int gk = m_->grain_of(k), gj = m_->grain_of(j);
  const int glo = std::min(gk, gj), ghi = std::max(gk, gj);
  const double nx = st.nx[oc], ny = st.ny[oc];
  double G[8];
  const std::size_t nterms = terms_.size();
  for (std::size_t t = 0; t < nterms && t < 8; ++t) {
    G[t] = factors_.terms[0].empty()
               ? 1.0
               : bond_correction(factors_.terms[0][t][k], factors_.terms[1][t][k], factors_.terms[0][t][j],
                                 factors_.terms[1][t][j], nx, ny);
  }
  const PointWeights& wts = m_->bonds.weights;
  if (!wts.empty()) {
    // theory.md §5.2: the bond energy carries (g_k + g_j) / 2 on every term;
    // the dilatation weight is the point's own h_k (theta_k sums k's bonds).
    const double gbar = 0.5 * (wts.g_at(k, st, oc) + wts.g_at(j, st, oc));
    for (std::size_t t = 0; t < nterms && t < 8; ++t) G[t] = gbar;
  }
  BondCoefs c;
  if (m_->material->uses_dilatation() && !wts.empty()) {
    c.gd = wts.h_at(k, st, oc) * st.weight[o] * st.inv_length[o];
  } else if (m_->material->uses_dilatation()) {
    const double Gd = factors_.dilatation[0].empty()
                          ? 1.0
                          : bond_correction(factors_.dilatation[0][k], factors_.dilatation[1][k],
                                            factors_.dilatation[0][j], factors_.dilatation[1][j], nx, ny);
    c.gd = Gd * st.weight[o] * st.inv_length[o];
  }
  c.cb = m_->material->bond_constant(st.phi[oc], glo, ghi, G) * st.weight[o] * st.inv_length[o];
  if (!(c.cb > 0.0) || !std::isfinite(c.cb)) {
    throw InputError(scene_.section("material").where("type").str() + ": material '" +
                     scene_.section("material").string("type") + "' gives the bond constant " + format_sig(c.cb) +
                     " at bond angle " + format_sig(st.phi[oc] * 180.0 / std::numbers::pi) +
                     " deg; bond constants must be positive and finite");
  }
  if (m_->damage) {
    BondFailureQuery q;
    q.phi = st.phi[oc];
    q.length = st.length[o];
    q.grain_k = glo;
    q.grain_j = ghi;
    q.no_fail = !m_->no_fail.empty() && (m_->no_fail[k] || m_->no_fail[j]);
    c.ecrit = m_->damage->critical_extension(q);
    if (std::isnan(c.ecrit)) {
      throw InputError("damage plugin '" + scene_.section("damage").string("type") +
                       "' gave no critical stretch (NaN) for a bond; see the material's fracture parameters");
    }
  } else {
    c.ecrit = kInf;
  }
  return c;
}

void ModelBuilder::build_bonds() {
  Grid& g = m_->grid;
  BondSystem& B = m_->bonds;
  const Stencil& st = B.stencil;
  const int n = st.size();
  const bool dil = m_->material->uses_dilatation();
  const bool dmg = static_cast<bool>(m_->damage);
  B.has_bond_state = dmg || !cracked_.empty();

  // Bulk: the whole family exists.  Deep: bulk, all neighbours bulk, one
  // grain, uncut, one no-fail state for all bonds and, with the moment
  // correction, the same weights as every neighbour: its coefficients
  // depend on the offset only.
  const std::size_t cells = g.cells();
  std::vector<unsigned char> bulk(cells, 0), cut(cells, 0);
  for (auto c : m_->points) {
    bool all = true;
    for (int o = 0; o < n && all; ++o) all = bond_exists(*m_, c, o);
    bulk[c] = all;
  }
  for (const auto& [k, o] : m_->precracked) cut[k] = 1;
  std::vector<int> table_of(cells, -1);
  std::vector<std::pair<int, int>> table_class;     // (grain, no_fail)
  std::vector<std::ptrdiff_t> table_representative;
  for (auto c : m_->points) {
    if (!bulk[c] || cut[c]) continue;
    const int gc = m_->grain_of(c);
    const bool nf = !m_->no_fail.empty() && m_->no_fail[c];
    bool deep = true;
    for (int o = 0; o < n && deep; ++o) {
      const auto j = c + st.lin[o];
      deep = bulk[j] && m_->grain_of(j) == gc && (nf || m_->no_fail.empty() || !m_->no_fail[j]) &&
             (B.weights.empty() || B.weights.same(c, j));
    }
    if (!deep) continue;
    int t = -1;
    for (std::size_t q = 0; q < table_class.size(); ++q) {
      if (table_class[q] == std::pair<int, int>{gc, nf}) t = static_cast<int>(q);
    }
    if (t < 0) {
      t = static_cast<int>(table_class.size());
      table_class.push_back({gc, nf});
      table_representative.push_back(c);
    }
    table_of[c] = t;
  }

  // Deep tables from a representative point of each class.
  const std::size_t tables = table_class.size();
  B.coef.table_cb.assign(tables * n, 0.0);
  if (dil) B.coef.table_gd.assign(tables * n, 0.0);
  if (dmg) B.coef.table_ecrit.assign(tables * n, 0.0);
  for (std::size_t t = 0; t < tables; ++t) {
    for (int o = 0; o < n; ++o) {
      const BondCoefs c = bond_coefs(table_representative[t], o);
      B.coef.table_cb[t * n + o] = c.cb;
      if (dil) B.coef.table_gd[t * n + o] = c.gd;
      if (dmg) B.coef.table_ecrit[t * n + o] = c.ecrit;
    }
  }

  // A short deep run between shallow points costs more in loop start-up
  // than its table saves: such runs join the shallow points around them,
  // so that rows cut into fewer, longer segments.
  constexpr int kMinDeepRun = 48;
  for (int j = 0; j < g.ny(); ++j) {
    int i = 0;
    while (i < g.nx()) {
      const int t = table_of[g.index(i, j)];
      int len = 1;
      while (i + len < g.nx() && table_of[g.index(i + len, j)] == t && g.exists(g.index(i + len, j))) ++len;
      if (t >= 0 && len < kMinDeepRun) {
        for (int q = 0; q < len; ++q) table_of[g.index(i + q, j)] = -1;
      }
      i += len;
    }
  }

  // Segments: runs of existing points of one class within a row.
  if (!B.use_neighbour_list) {
    for (int j = 0; j < g.ny(); ++j) {
      int i = 0;
      while (i < g.nx()) {
        const auto c = g.index(i, j);
        if (!g.exists(c)) {
          ++i;
          continue;
        }
        Segment s;
        s.row = j;
        s.i0 = i;
        s.cell0 = c;
        s.table = table_of[c];
        s.deep = s.table >= 0;
        // Shallow runs are cut where the family becomes complete (bulk) or
        // stops being so: the bulk part of a row has every bond, so with all
        // of them alive it takes the unmasked loop, while the points by a
        // free surface (whose missing neighbours clear their alive bits)
        // would otherwise make the whole row masked.
        int len = 0;
        while (i + len < g.nx() && len < kMaxSegmentLength) {
          const auto cc = g.index(i + len, j);
          if (!g.exists(cc) || table_of[cc] != s.table || bulk[cc] != bulk[c]) break;
          ++len;
        }
        s.length = len;
        s.words = (len + 63) / 64;
        B.segments.push_back(s);
        i += len;
      }
    }
    // Shallow coefficients, [offset][point] per segment.
    std::size_t coef_size = 0, bit_words = 0;
    for (auto& s : B.segments) {
      if (!s.deep) {
        s.coef = coef_size;
        coef_size += static_cast<std::size_t>(n) * s.length;
      }
      if (B.has_bond_state) {
        s.bits = bit_words;
        bit_words += static_cast<std::size_t>(n) * s.words;
      }
    }
    B.coef.cb.assign(coef_size, 0.0);
    if (dil) B.coef.gd.assign(coef_size, 0.0);
    if (dmg) B.coef.ecrit.assign(coef_size, 0.0);
    if (B.has_bond_state) B.alive.assign(bit_words, 0);
    for (const auto& s : B.segments) {
      for (int o = 0; o < n; ++o) {
        for (int i = 0; i < s.length; ++i) {
          const std::ptrdiff_t k = s.cell0 + i;
          const bool exists = bond_exists(*m_, k, o);
          const bool alive = exists && !is_cracked(k, o);
          if (B.has_bond_state && alive) {
            B.alive[s.bits + static_cast<std::size_t>(o) * s.words + i / 64] |= std::uint64_t{1} << (i % 64);
          }
          if (s.deep || !exists) continue;
          const BondCoefs c = bond_coefs(k, o);
          const std::size_t at = s.coef + static_cast<std::size_t>(o) * s.length + i;
          B.coef.cb[at] = c.cb;
          if (dil) B.coef.gd[at] = c.gd;
          if (dmg) B.coef.ecrit[at] = c.ecrit;
        }
      }
    }
  }

  // Initial family weight (eq. 28 denominator) and the bond count.
  if (B.has_bond_state) B.family_weight.assign(cells, 0.0);
  std::size_t bonds = 0;
  for (auto k : m_->points) {
    double wsum = 0.0;
    for (int o = 0; o < n; ++o) {
      if (!bond_exists(*m_, k, o)) continue;
      wsum += st.weight[o];
      bonds += !is_cracked(k, o);
    }
    if (B.has_bond_state) B.family_weight[k] = wsum;
  }
  B.bond_count = bonds;
}

void ModelBuilder::build_neighbour_list() {
  BondSystem& B = m_->bonds;
  NeighbourList& l = B.list;
  const Stencil& st = B.stencil;
  const bool dil = m_->material->uses_dilatation();
  l.point = m_->points;
  l.begin.push_back(0);
  for (auto k : m_->points) {
    for (int o = 0; o < st.size(); ++o) {
      const auto j = k + st.lin[o];
      if (!bond_exists(*m_, k, o)) continue;
      const BondCoefs c = bond_coefs(k, o);
      l.neighbour.push_back(j);
      l.xi_x.push_back(st.xi_x[o]);
      l.xi_y.push_back(st.xi_y[o]);
      l.length.push_back(st.length[o]);
      l.weight.push_back(st.weight[o]);
      l.offset.push_back(o);
      if (dil) l.gd.push_back(c.gd);
      l.cb.push_back(c.cb);
      l.ecrit.push_back(c.ecrit);
      l.alive.push_back(is_cracked(k, o) ? 0 : 1);
    }
    l.begin.push_back(l.neighbour.size());
  }
  if (!dil) l.gd.assign(l.cb.size(), 0.0);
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
    for (std::size_t p = 0; p < B.list.point.size(); p += 512) blocks.push_back({p, std::min(p + 512, B.list.point.size())});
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
