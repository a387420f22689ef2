// The bond system of a model (bond_system.hpp): point classes, segments,
// coefficient channels, alive bits and the neighbour list, each built by a
// function of its own.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "model_builder.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

// A short deep run between shallow points costs more in loop start-up than
// its table saves.
constexpr int kMinDeepRun = 48;
// A shallow segment is pieced (lattice.shallow_bonds = "auto") when its
// pieces are on average at least this long: shorter pieces cost more to
// expand than per-bond arrays cost to read (the s43 benchmark, 250 x 250
// points and m = 6, has pieces 8 points long and is 10 % slower with them;
// docs/performance.md).
constexpr int kMinMeanPiece = 16;

struct ClassKeyHash {
  std::size_t operator()(const std::vector<std::uint64_t>& key) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t v : key) h = (h ^ v) * 0x100000001b3ull + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};

// A pool entry: the coefficients of bonds at one offset between two classes.
struct PoolKey {
  int o, ck, cj;
  bool operator==(const PoolKey&) const = default;
};
struct PoolKeyHash {
  std::size_t operator()(const PoolKey& k) const {
    const std::uint64_t h =
        (static_cast<std::uint64_t>(k.ck) << 32 | static_cast<std::uint32_t>(k.cj)) * 0x9e3779b97f4a7c15ull +
        static_cast<std::uint64_t>(k.o);
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

}  // namespace

struct ModelBuilder::PiecePool {
  std::unordered_map<PoolKey, std::uint32_t, PoolKeyHash> entry;
};

ModelBuilder::BondValues ModelBuilder::bond_coefs(std::ptrdiff_t k, int o) const {
  const Stencil& st = m_->bonds.stencil;
  const ChannelSet held = m_->bonds.channels;
  const std::ptrdiff_t j = k + st.lin[o];
  const int oc = st.canonical[o];  // both ends of a bond use the same direction: bitwise symmetric
  const int gk = m_->grain_of(k), gj = m_->grain_of(j);
  const int glo = std::min(gk, gj), ghi = std::max(gk, gj);
  const double nx = st.nx[oc], ny = st.ny[oc];
  std::vector<double>& G = term_factors_;
  G.resize(terms_.size());
  const PointWeights& wts = m_->bonds.weights;
  if (!wts.empty()) {
    // theory.md §5.2: the bond energy carries (g_k + g_j) / 2 on every term;
    // the dilatation weight is the point's own h_k (theta_k sums k's bonds).
    std::fill(G.begin(), G.end(), 0.5 * (wts.g_at(k, st, oc) + wts.g_at(j, st, oc)));
  } else {
    for (std::size_t t = 0; t < G.size(); ++t) {
      G[t] = factors_.terms[0].empty() ? 1.0
                                       : bond_correction(factors_.terms[0][t][k], factors_.terms[1][t][k],
                                                         factors_.terms[0][t][j], factors_.terms[1][t][j], nx, ny);
    }
  }
  BondValues c{};
  if (held.has(Channel::Dilatation)) {
    const double Gd = !wts.empty() ? wts.h_at(k, st, oc)
                      : factors_.dilatation[0].empty()
                          ? 1.0
                          : bond_correction(factors_.dilatation[0][k], factors_.dilatation[1][k],
                                            factors_.dilatation[0][j], factors_.dilatation[1][j], nx, ny);
    c[static_cast<int>(Channel::Dilatation)] = Gd * st.weight[o] * st.inv_length[o];
  }
  double& cb = c[static_cast<int>(Channel::Stiffness)];
  cb = m_->material->bond_constant(st.phi[oc], st.length[o], glo, ghi, G) * st.weight[o] * st.inv_length[o];
  // 0 is allowed: a micromodulus may vanish at the horizon (pmb_conical).
  if (!(cb >= 0.0) || !std::isfinite(cb)) {
    throw InputError(scene_.section("material").where("type").str() + ": material '" +
                     scene_.section("material").string("type") + "' gives the bond constant " + format_sig(cb) +
                     " at bond angle " + format_sig(st.phi[oc] * 180.0 / std::numbers::pi) +
                     " deg; bond constants must be finite and not negative");
  }
  if (held.has(Channel::CriticalExtension)) {
    BondFailureQuery q;
    q.phi = st.phi[oc];
    q.length = st.length[o];
    q.grain_k = glo;
    q.grain_j = ghi;
    q.no_fail = !m_->no_fail.empty() && (m_->no_fail[k] || m_->no_fail[j]);
    double& ecrit = c[static_cast<int>(Channel::CriticalExtension)];
    ecrit = m_->damage->critical_extension(q);
    if (std::isnan(ecrit)) {
      throw InputError("damage plugin '" + scene_.section("damage").string("type") +
                       "' gave no critical stretch (NaN) for a bond; see the material's fracture parameters");
    }
  }
  return c;
}

// Bulk: the whole family exists.  Deep: bulk, all neighbours bulk, one grain,
// uncut, one no-fail state for all bonds and, with the moment correction,
// the same weights as every neighbour: its coefficients depend on the
// offset only, and come from the table of its (grain, no-fail) class.
ModelBuilder::PointClasses ModelBuilder::classify_points() const {
  const BondSystem& B = m_->bonds;
  const Stencil& st = B.stencil;
  const int n = st.size();
  const std::size_t cells = m_->grid.cells();
  PointClasses pc;
  pc.bulk.assign(cells, 0);
  pc.table_of.assign(cells, -1);
  pc.cut.assign(cells, 0);
  std::vector<unsigned char>& cut = pc.cut;
  for (auto c : m_->points) {
    bool all = true;
    for (int o = 0; o < n && all; ++o) all = bond_exists(*m_, c, o);
    pc.bulk[c] = all;
  }
  for (const auto& [k, o] : m_->precracked) cut[k] = 1;
  std::vector<std::pair<int, int>> table_class;  // (grain, no_fail)
  for (auto c : m_->points) {
    if (!pc.bulk[c] || cut[c]) continue;
    const int gc = m_->grain_of(c);
    const bool nf = !m_->no_fail.empty() && m_->no_fail[c];
    bool deep = true;
    for (int o = 0; o < n && deep; ++o) {
      const auto j = c + st.lin[o];
      deep = pc.bulk[j] && m_->grain_of(j) == gc && (nf || m_->no_fail.empty() || !m_->no_fail[j]) &&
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
      pc.representative.push_back(c);
    }
    pc.table_of[c] = t;
  }
  return pc;
}

// Deep runs shorter than kMinDeepRun join the shallow points around them, so
// that rows cut into fewer, longer segments.
void ModelBuilder::merge_short_deep_runs(std::vector<int>& table_of) const {
  const Grid& g = m_->grid;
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
}

// Segments: runs of existing points of one class within a row.  Shallow runs
// are also cut where the family becomes complete (bulk) or stops being so:
// the bulk part of a row has every bond, so with all of them alive it takes
// the unmasked loop, while the points by a free surface (whose missing
// neighbours clear their alive bits) would otherwise make the whole row
// masked.  For the same reason they are cut where a pre-crack starts or
// stops cutting a point's bonds: only the points by the crack take the
// masked loop (the s43 benchmark 5 % faster).  Without bond state there is
// no masked loop, and rows are not cut at the bulk: two short segments by
// each edge cost more than one (elastic scenes 12-15 % faster, one thread).
// Then the layout of each shallow segment (pieces or arrays) and the
// offsets of its coefficients and alive bits.
void ModelBuilder::cut_segments(const PointClasses& pc) {
  const Grid& g = m_->grid;
  BondSystem& B = m_->bonds;
  // Without bond state a missing bond has zero coefficients, no alive bit.
  const bool cut_at_bulk = B.has_bond_state;
  const std::ptrdiff_t max_lin =
      B.stencil.lin.empty() ? 0 : *std::max_element(B.stencil.lin.begin(), B.stencil.lin.end());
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
      s.table = pc.table_of[c];
      s.deep = s.table >= 0;
      int len = 0;
      while (i + len < g.nx() && len < kMaxSegmentLength) {
        const auto cc = g.index(i + len, j);
        if (!g.exists(cc) || pc.table_of[cc] != s.table || (cut_at_bulk && pc.bulk[cc] != pc.bulk[c]) ||
            pc.cut[cc] != pc.cut[c])
          break;
        ++len;
      }
      s.length = len;
      s.words = (len + 63) / 64;
      const int lanes = (len + kVectorLanes - 1) / kVectorLanes * kVectorLanes;
      s.lanes = c + max_lin + lanes <= static_cast<std::ptrdiff_t>(g.cells()) ? lanes : len;
      B.segments.push_back(s);
      i += len;
    }
  }
  const std::size_t n = B.stencil.size();
  std::size_t coef_size = 0, bit_words = 0, pieces = 0;
  for (auto& s : B.segments) {
    if (!s.deep) {
      const int count = count_pieces(pc, s);
      s.pieced =
          B.shallow_layout == ShallowLayout::Pieces ||
          (B.shallow_layout == ShallowLayout::Auto && static_cast<std::size_t>(kMinMeanPiece) * count <= n * s.length);
      s.coef = s.pieced ? pieces : coef_size;
      (s.pieced ? pieces : coef_size) += s.pieced ? count : n * s.length;
    }
    if (B.has_bond_state) {
      s.bits = bit_words;
      bit_words += n * s.words;
    }
  }
  for (int q = 0; q < kChannelCount; ++q) {
    // The last segment's extra lanes (Segment::lanes) read past its array.
    if (B.channels.has(static_cast<Channel>(q))) B.coef.shallow[q].assign(coef_size + kVectorLanes, 0.0);
  }
  if (B.has_bond_state) B.alive.assign(bit_words, 0);
  B.coef.pieces.reserve(pieces);
  B.coef.pool.assign(kChannelCount, 0.0);  // entry 0: the void bond
}

// The bond class of every point (bond_system.hpp): bond_coefs reads of an
// end its grain, its no-fail flag and its correction factors and weights,
// and nothing else, so two points equal in all of these, bitwise, give
// equal coefficients to their bonds at equal offsets.
void ModelBuilder::assign_bond_classes(PointClasses& pc) const {
  std::vector<const std::vector<double>*> values;  // the per-cell values bond_coefs reads
  for (int a = 0; a < 2; ++a) {
    if (!factors_.dilatation[a].empty()) values.push_back(&factors_.dilatation[a]);
    for (const auto& t : factors_.terms[a]) {
      if (!t.empty()) values.push_back(&t);
    }
  }
  const PointWeights& w = m_->bonds.weights;
  for (const auto& v : w.h) {
    if (!v.empty()) values.push_back(&v);
  }
  for (const auto& v : w.g) {
    if (!v.empty()) values.push_back(&v);
  }
  std::unordered_map<std::vector<std::uint64_t>, int, ClassKeyHash> classes;
  std::vector<std::uint64_t> key(2 + values.size());
  pc.bond_class.assign(m_->grid.cells(), -1);
  for (auto c : m_->points) {
    key[0] = static_cast<std::uint64_t>(m_->grain_of(c));
    key[1] = !m_->no_fail.empty() && m_->no_fail[c];
    for (std::size_t q = 0; q < values.size(); ++q) key[2 + q] = std::bit_cast<std::uint64_t>((*values[q])[c]);
    pc.bond_class[c] = classes.try_emplace(key, static_cast<int>(classes.size())).first->second;
  }
}

namespace {

// The classes at the two ends of bond (k, o), as one value: 0 for a bond
// that does not exist (every such bond has the void coefficients).
std::uint64_t end_classes(const Model& m, const std::vector<int>& bond_class, std::ptrdiff_t k, int o) {
  if (!bond_exists(m, k, o)) return 0;
  const std::ptrdiff_t j = k + m.bonds.stencil.lin[o];
  return static_cast<std::uint64_t>(bond_class[k] + 1) << 32 | static_cast<std::uint32_t>(bond_class[j] + 1);
}

}  // namespace

// The pieces a shallow segment would have: per offset, the runs of points
// whose bonds join the same two classes.
int ModelBuilder::count_pieces(const PointClasses& pc, const Segment& s) const {
  int pieces = 0;
  for (int o = 0; o < m_->bonds.stencil.size(); ++o) {
    std::uint64_t previous = ~std::uint64_t{0};
    for (int i = 0; i < s.length; ++i) {
      const std::uint64_t ends = end_classes(*m_, pc.bond_class, s.cell0 + i, o);
      pieces += ends != previous;
      previous = ends;
    }
  }
  return pieces;
}

// The pieces of a pieced segment, with a pool entry for every (offset,
// class, class) met for the first time, from that bond's coefficients.
void ModelBuilder::fill_pieces(const PointClasses& pc, const Segment& s, PiecePool& pool) {
  BondCoefficients& coef = m_->bonds.coef;
  for (int o = 0; o < m_->bonds.stencil.size(); ++o) {
    int i = 0;
    while (i < s.length) {
      const std::ptrdiff_t k = s.cell0 + i;
      const std::uint64_t ends = end_classes(*m_, pc.bond_class, k, o);
      int end = i + 1;
      while (end < s.length && end_classes(*m_, pc.bond_class, s.cell0 + end, o) == ends) ++end;
      std::uint32_t entry = 0;
      if (ends != 0) {
        const PoolKey key{o, pc.bond_class[k], pc.bond_class[k + m_->bonds.stencil.lin[o]]};
        const auto [at, added] =
            pool.entry.try_emplace(key, static_cast<std::uint32_t>(coef.pool.size() / kChannelCount));
        if (added) {
          const BondValues c = bond_coefs(k, o);
          coef.pool.insert(coef.pool.end(), c.begin(), c.end());
        }
        entry = at->second;
      }
      coef.pieces.push_back({entry, static_cast<std::uint16_t>(end)});
      i = end;
    }
  }
}

namespace {

// Lowers floor[o] to the critical extension of every existing bond of the
// pieces of a pieced segment (its first piece `first`, `length` points).
void lower_floor_to_pieces(const BondCoefficients& coef, std::size_t first, int length, double* floor) {
  const int crit = static_cast<int>(Channel::CriticalExtension);
  int o = 0;
  for (std::size_t p = first; p < coef.pieces.size(); ++p) {
    const BondPiece& piece = coef.pieces[p];
    if (piece.entry != 0) floor[o] = std::min(floor[o], coef.pool[piece.entry * kChannelCount + crit]);
    o += piece.end == length;
  }
}

}  // namespace

// Deep tables from a representative point of each class.
void ModelBuilder::fill_deep_tables(const std::vector<std::ptrdiff_t>& representative) {
  BondSystem& B = m_->bonds;
  const int n = B.stencil.size();
  for (int q = 0; q < kChannelCount; ++q) {
    if (B.channels.has(static_cast<Channel>(q))) B.coef.table[q].assign(representative.size() * n, 0.0);
  }
  for (std::size_t t = 0; t < representative.size(); ++t) {
    for (int o = 0; o < n; ++o) {
      const BondValues c = bond_coefs(representative[t], o);
      for (int q = 0; q < kChannelCount; ++q) {
        if (!B.coef.table[q].empty()) B.coef.table[q][t * n + o] = c[q];
      }
    }
  }
}

// The alive bit of every bond of every segment, the pieces of pieced
// segments and the channels of the existing bonds of the other shallow ones.
void ModelBuilder::fill_segment_bonds(const PointClasses& pc) {
  BondSystem& B = m_->bonds;
  const int n = B.stencil.size();
  PiecePool pool;
  double* floor = nullptr;
  if (B.channels.has(Channel::CriticalExtension)) {
    B.coef.critical_floor.assign(B.segments.size() * static_cast<std::size_t>(n), HUGE_VAL);
    B.near_critical.assign(B.segments.size(), 0);
  }
  for (std::size_t index = 0; index < B.segments.size(); ++index) {
    const Segment& s = B.segments[index];
    if (!B.coef.critical_floor.empty()) floor = B.coef.critical_floor.data() + index * n;
    if (s.pieced) {
      const std::size_t first = B.coef.pieces.size();
      fill_pieces(pc, s, pool);
      if (floor) lower_floor_to_pieces(B.coef, first, s.length, floor);
    }
    for (int o = 0; o < n; ++o) {
      for (int i = 0; i < s.length; ++i) {
        const std::ptrdiff_t k = s.cell0 + i;
        const bool exists = bond_exists(*m_, k, o);
        const bool alive = exists && !is_cracked(k, o);
        if (B.has_bond_state && alive) {
          B.alive[s.bits + static_cast<std::size_t>(o) * s.words + i / 64] |= std::uint64_t{1} << (i % 64);
        }
        if (s.deep || s.pieced || !exists) continue;
        const BondValues c = bond_coefs(k, o);
        const std::size_t at = s.coef + static_cast<std::size_t>(o) * s.length + i;
        for (int q = 0; q < kChannelCount; ++q) {
          if (!B.coef.shallow[q].empty()) B.coef.shallow[q][at] = c[q];
        }
        if (floor) floor[o] = std::min(floor[o], c[static_cast<int>(Channel::CriticalExtension)]);
      }
    }
  }
}

// Initial family weight (eq. 28 denominator) and the bond count.
void ModelBuilder::count_families() {
  BondSystem& B = m_->bonds;
  const Stencil& st = B.stencil;
  if (B.has_bond_state) B.family_weight.assign(m_->grid.cells(), 0.0);
  std::size_t bonds = 0;
  for (auto k : m_->points) {
    double wsum = 0.0;
    for (int o = 0; o < st.size(); ++o) {
      if (!bond_exists(*m_, k, o)) continue;
      wsum += st.weight[o];
      bonds += !is_cracked(k, o);
    }
    if (B.has_bond_state) B.family_weight[k] = wsum;
  }
  B.bond_count = bonds;
}

void ModelBuilder::build_bonds() {
  BondSystem& B = m_->bonds;
  B.channels = m_->material->channels();
  if (m_->damage) B.channels.add(Channel::CriticalExtension);
  B.has_bond_state = static_cast<bool>(m_->damage) || precracks_anywhere_;
  PointClasses pc = classify_points();
  fill_deep_tables(pc.representative);
  merge_short_deep_runs(pc.table_of);
  if (!B.use_neighbour_list) {
    assign_bond_classes(pc);
    cut_segments(pc);
    fill_segment_bonds(pc);
  }
  count_families();
}

void ModelBuilder::build_neighbour_list() {
  BondSystem& B = m_->bonds;
  NeighbourList& l = B.list;
  const Stencil& st = B.stencil;
  l.point = m_->points;
  l.begin.push_back(0);
  for (auto k : m_->points) {
    for (int o = 0; o < st.size(); ++o) {
      const auto j = k + st.lin[o];
      if (!bond_exists(*m_, k, o)) continue;
      const BondValues c = bond_coefs(k, o);
      l.neighbour.push_back(j);
      l.xi_x.push_back(st.xi_x[o]);
      l.xi_y.push_back(st.xi_y[o]);
      l.length.push_back(st.length[o]);
      l.weight.push_back(st.weight[o]);
      l.offset.push_back(o);
      for (int q = 0; q < kChannelCount; ++q) {
        if (B.channels.has(static_cast<Channel>(q))) l.ch[q].push_back(c[q]);
      }
      l.alive.push_back(is_cracked(k, o) ? 0 : 1);
    }
    l.begin.push_back(l.neighbour.size());
  }
}

}  // namespace pdsim
