// Kernels of the bond-based models (SPEC 3.3, 3.4).
#include <algorithm>
#include <cmath>

#include "pdsim/kernels/bond_loops.hpp"
#include "pdsim/kernels/bond_math.hpp"
#include "pdsim/materials/bond_model.hpp"

namespace pdsim {

using namespace kernels;

namespace {

// Nonlinear force, with the damage test fused in: a bond whose extension
// exceeds its critical extension s0 |xi| breaks for good (SPEC 6, errata E3).
struct ForcePass {
  const KernelArgs& a;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double ax[kMaxSegmentLength] = {};
    alignas(64) double ay[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    const bool damage = Bits && a.damage;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& c,
                                                      std::uint64_t word, int first, int last) {
      const double xx = st.xi_x[o], xy = st.xi_y[o], len = st.length[o], il = st.inv_length[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      std::uint64_t broken = 0;
      for (int i = first; i < last; ++i) {
        const BondKinematics k = bond_kinematics(xx, xy, len, uxj[i] - uxk[i], uyj[i] - uyk[i]);
        const double cb = c.cb[i];
        bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        if (damage) {
          const bool brk = on && k.ext > c.ecrit[i];
          broken |= static_cast<std::uint64_t>(brk) << (i & 63);
          on = on && !brk;
        }
        // f = c' w s e = cb (ext / |xi|) (y / |y|)
        const double t = on ? cb * il * k.ext * k.inv_y : 0.0;
        ax[i] += t * k.yx;
        ay[i] += t * k.yy;
      }
      return broken;
    });
    std::copy(ax, ax + s.length, a.fields.fx + s.cell0);
    std::copy(ay, ay + s.length, a.fields.fy + s.cell0);
  }
};

struct LinearPass {
  const KernelArgs& a;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double ax[kMaxSegmentLength] = {};
    alignas(64) double ay[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& c,
                                                      std::uint64_t word, int first, int last) {
      const double nx = st.nx[o], ny = st.ny[o], il = st.inv_length[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      for (int i = first; i < last; ++i) {
        const double cb = c.cb[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        // Linearised: s = n.eta / |xi|, e = n.
        const double t = on ? cb * il * (nx * (uxj[i] - uxk[i]) + ny * (uyj[i] - uyk[i])) : 0.0;
        ax[i] += t * nx;
        ay[i] += t * ny;
      }
      return std::uint64_t{0};
    });
    std::copy(ax, ax + s.length, a.fields.fx + s.cell0);
    std::copy(ay, ay + s.length, a.fields.fy + s.cell0);
  }
};

struct EnergyPass {
  const KernelArgs& a;
  double* W;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double acc[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& c,
                                                      std::uint64_t word, int first, int last) {
      const double xx = st.xi_x[o], xy = st.xi_y[o], len = st.length[o], il = st.inv_length[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      for (int i = first; i < last; ++i) {
        const BondKinematics k = bond_kinematics(xx, xy, len, uxj[i] - uxk[i], uyj[i] - uyk[i]);
        const double cb = c.cb[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        // 1/4 c' w s^2 |xi| = 1/4 cb ext^2 / |xi|
        acc[i] += on ? 0.25 * cb * il * k.ext * k.ext : 0.0;
      }
      return std::uint64_t{0};
    });
    std::copy(acc, acc + s.length, W + s.cell0);
  }
};

// Gershgorin row bound and diagonal of the linear stiffness K = -df/du.
// For the bond (k, j): df_k/du_j = cb/|xi| n n^T and df_k/du_k = -cb/|xi| n n^T.
struct RowsPass {
  const KernelArgs& a;
  double* bound;
  double* diag_x;
  double* diag_y;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double bx[kMaxSegmentLength] = {}, by[kMaxSegmentLength] = {};
    alignas(64) double dx[kMaxSegmentLength] = {}, dy[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t, const OffsetCoefs<Deep>& c,
                                                      std::uint64_t word, int first, int last) {
      const double nx = st.nx[o], ny = st.ny[o], il = st.inv_length[o];
      const double an = std::abs(nx) + std::abs(ny);
      for (int i = first; i < last; ++i) {
        const double cb = c.cb[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        const double k = on ? cb * il : 0.0;
        bx[i] += 2.0 * k * std::abs(nx) * an;
        by[i] += 2.0 * k * std::abs(ny) * an;
        dx[i] += k * nx * nx;
        dy[i] += k * ny * ny;
      }
      return std::uint64_t{0};
    });
    for (int i = 0; i < s.length; ++i) {
      bound[s.cell0 + i] = std::max(bx[i], by[i]);
      diag_x[s.cell0 + i] = dx[i];
      diag_y[s.cell0 + i] = dy[i];
    }
  }
};

}  // namespace

void BondBasedMaterial::force(const KernelArgs& a, Block block) const {
  const BondSystem& b = a.bonds;
  if (!b.use_neighbour_list) {
    const ForcePass pass{a};
    for (std::size_t s = block.begin; s < block.end; ++s) dispatch_segment(b, b.segments[s], pass);
    return;
  }
  const NeighbourList& l = b.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double ax = 0.0, ay = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const BondKinematics kin = bond_kinematics(l.xi_x[q], l.xi_y[q], l.length[q], a.fields.ux[j] - a.fields.ux[k],
                                                 a.fields.uy[j] - a.fields.uy[k]);
      if (a.damage && on && kin.ext > l.ecrit[q]) {
        a.list_alive[q] = 0;
        on = false;
      }
      const double t = on ? l.cb[q] / l.length[q] * kin.ext * kin.inv_y : 0.0;
      ax += t * kin.yx;
      ay += t * kin.yy;
    });
    a.fields.fx[l.point[p]] = ax;
    a.fields.fy[l.point[p]] = ay;
  }
}

void BondBasedMaterial::linear_force(const KernelArgs& a, Block block) const {
  const BondSystem& b = a.bonds;
  if (!b.use_neighbour_list) {
    const LinearPass pass{a};
    for (std::size_t s = block.begin; s < block.end; ++s) dispatch_segment(b, b.segments[s], pass);
    return;
  }
  const NeighbourList& l = b.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double ax = 0.0, ay = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const double il = 1.0 / l.length[q], nx = l.xi_x[q] * il, ny = l.xi_y[q] * il;
      const double t =
          on ? l.cb[q] * il * (nx * (a.fields.ux[j] - a.fields.ux[k]) + ny * (a.fields.uy[j] - a.fields.uy[k])) : 0.0;
      ax += t * nx;
      ay += t * ny;
    });
    a.fields.fx[l.point[p]] = ax;
    a.fields.fy[l.point[p]] = ay;
  }
}

void BondBasedMaterial::energy_density(const KernelArgs& a, Block block, double* W) const {
  const BondSystem& b = a.bonds;
  if (!b.use_neighbour_list) {
    const EnergyPass pass{a, W};
    for (std::size_t s = block.begin; s < block.end; ++s) dispatch_segment(b, b.segments[s], pass);
    return;
  }
  const NeighbourList& l = b.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double acc = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const BondKinematics kin = bond_kinematics(l.xi_x[q], l.xi_y[q], l.length[q], a.fields.ux[j] - a.fields.ux[k],
                                                 a.fields.uy[j] - a.fields.uy[k]);
      acc += on ? 0.25 * l.cb[q] / l.length[q] * kin.ext * kin.ext : 0.0;
    });
    W[l.point[p]] = acc;
  }
}

void BondBasedMaterial::stiffness_rows(const KernelArgs& a, Block block, int pass, double*, double* bound,
                                       double* diag_x, double* diag_y) const {
  if (pass != 1) return;  // one phase suffices for bond-based models
  const BondSystem& b = a.bonds;
  if (!b.use_neighbour_list) {
    const RowsPass rows{a, bound, diag_x, diag_y};
    for (std::size_t s = block.begin; s < block.end; ++s) dispatch_segment(b, b.segments[s], rows);
    return;
  }
  const NeighbourList& l = b.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double bx = 0, by = 0, dx = 0, dy = 0;
    list_loop(l, p, [&](std::ptrdiff_t, std::ptrdiff_t, std::size_t q, bool on) {
      const double il = 1.0 / l.length[q], nx = l.xi_x[q] * il, ny = l.xi_y[q] * il;
      const double k = on ? l.cb[q] * il : 0.0, an = std::abs(nx) + std::abs(ny);
      bx += 2.0 * k * std::abs(nx) * an;
      by += 2.0 * k * std::abs(ny) * an;
      dx += k * nx * nx;
      dy += k * ny * ny;
    });
    bound[l.point[p]] = std::max(bx, by);
    diag_x[l.point[p]] = dx;
    diag_y[l.point[p]] = dy;
  }
}

}  // namespace pdsim
