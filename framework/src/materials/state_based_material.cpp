// Kernels of the ordinary state-based models (SPEC 3.1, 3.2).
#include <algorithm>
#include <cmath>

#include "pdsim/kernels/bond_loops.hpp"
#include "pdsim/kernels/bond_math.hpp"
#include "pdsim/materials/bond_model.hpp"

namespace pdsim {

using namespace kernels;

namespace {

// The constant factors of SPEC 3.1: theta = D sum gd Lambda s,
// f = [A gd/|xi| Lambda (theta_k + theta_j) + B cb s] e.
struct Constants {
  double D;  // d delta
  double A;  // 2 a d delta
  double B;  // 4 delta
};

template <bool Linear>
struct DilatationPass {
  const KernelArgs& a;
  Constants c;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double acc[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& k,
                                                      std::uint64_t word, int first, int last) {
      const double xx = st.xi_x[o], xy = st.xi_y[o], len = st.length[o], il = st.inv_length[o];
      const double nx = st.nx[o], ny = st.ny[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      for (int i = first; i < last; ++i) {
        const double gd = k.gd[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || k.cb[i] != 0.0);
        const double ex = uxj[i] - uxk[i], ey = uyj[i] - uyk[i];
        double v;
        if constexpr (Linear) {
          v = gd * il * (nx * ex + ny * ey);
        } else {
          const BondKinematics b = bond_kinematics(xx, xy, len, ex, ey);
          v = gd * il * bond_lambda(b, len, il) * b.ext;
        }
        acc[i] += on ? v : 0.0;
      }
      return std::uint64_t{0};
    });
    for (int i = 0; i < s.length; ++i) a.fields.theta[s.cell0 + i] = c.D * acc[i];
  }
};

template <bool Linear>
struct ForcePass {
  const KernelArgs& a;
  Constants c;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double ax[kMaxSegmentLength] = {};
    alignas(64) double ay[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    const double* thk = a.fields.theta + s.cell0;
    const bool damage = !Linear && Bits && a.damage;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& k,
                                                      std::uint64_t word, int first, int last) {
      const double xx = st.xi_x[o], xy = st.xi_y[o], len = st.length[o], il = st.inv_length[o];
      const double nx = st.nx[o], ny = st.ny[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      const double* thj = thk + lin;
      std::uint64_t broken = 0;
      for (int i = first; i < last; ++i) {
        const double gd = k.gd[i], cb = k.cb[i];
        bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        const double ex = uxj[i] - uxk[i], ey = uyj[i] - uyk[i];
        double fxb, fyb;
        if constexpr (Linear) {
          const double t = c.A * gd * il * (thk[i] + thj[i]) + c.B * cb * il * (nx * ex + ny * ey);
          fxb = t * nx;
          fyb = t * ny;
        } else {
          const BondKinematics b = bond_kinematics(xx, xy, len, ex, ey);
          if (damage) {
            const bool brk = on && b.ext > k.ecrit[i];
            broken |= static_cast<std::uint64_t>(brk) << (i & 63);
            on = on && !brk;
          }
          const double lambda = bond_lambda(b, len, il);
          const double t = (c.A * gd * il * lambda * (thk[i] + thj[i]) + c.B * cb * il * b.ext) * b.inv_y;
          fxb = t * b.yx;
          fyb = t * b.yy;
        }
        ax[i] += on ? fxb : 0.0;
        ay[i] += on ? fyb : 0.0;
      }
      return broken;
    });
    std::copy(ax, ax + s.length, a.fields.fx + s.cell0);
    std::copy(ay, ay + s.length, a.fields.fy + s.cell0);
  }
};

struct EnergyPass {
  const KernelArgs& a;
  double a_coef, delta;
  double* W;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double acc[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* uxk = a.fields.ux + s.cell0;
    const double* uyk = a.fields.uy + s.cell0;
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& k,
                                                      std::uint64_t word, int first, int last) {
      const double xx = st.xi_x[o], xy = st.xi_y[o], len = st.length[o], il = st.inv_length[o];
      const double* uxj = uxk + lin;
      const double* uyj = uyk + lin;
      for (int i = first; i < last; ++i) {
        const double cb = k.cb[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        const BondKinematics b = bond_kinematics(xx, xy, len, uxj[i] - uxk[i], uyj[i] - uyk[i]);
        acc[i] += on ? cb * il * b.ext * b.ext : 0.0;
      }
      return std::uint64_t{0};
    });
    for (int i = 0; i < s.length; ++i) {
      const double th = a.fields.theta[s.cell0 + i];
      W[s.cell0 + i] = a_coef * th * th + delta * acc[i];
    }
  }
};

// Gershgorin rows of K = -df/du (SPEC 7).  Pass 0: T_k, the absolute column
// sum of d theta_k / du; pass 1: the row bound
//   sum_j [ 2 B cb/|xi| |n_a| (|n_x| + |n_y|) + |A| gd/|xi| |n_a| (T_k + T_j) ]
// and the diagonal B sum cb/|xi| n_a^2 + A D (S_a^2 + sum (gd/|xi|)^2 n_a^2),
// S_a = sum gd/|xi| n_a.
struct RowsPass {
  const KernelArgs& a;
  Constants c;
  int pass;
  double* T;
  double* bound;
  double* diag_x;
  double* diag_y;
  template <bool Deep, bool Bits>
  void operator()(const Segment& s) const {
    alignas(64) double t0[kMaxSegmentLength] = {}, bx[kMaxSegmentLength] = {}, by[kMaxSegmentLength] = {};
    alignas(64) double dx[kMaxSegmentLength] = {}, dy[kMaxSegmentLength] = {};
    alignas(64) double sx[kMaxSegmentLength] = {}, sy[kMaxSegmentLength] = {};
    alignas(64) double qx[kMaxSegmentLength] = {}, qy[kMaxSegmentLength] = {};
    const Stencil& st = a.bonds.stencil;
    const double* Tk = T + s.cell0;
    const double absA = std::abs(c.A);
    segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& k,
                                                      std::uint64_t word, int first, int last) {
      const double nx = st.nx[o], ny = st.ny[o], il = st.inv_length[o];
      const double anx = std::abs(nx), any = std::abs(ny), an = anx + any;
      const double* Tj = Tk + lin;
      for (int i = first; i < last; ++i) {
        const double cb = k.cb[i];
        const bool on = Bits ? bit_set(word, i) : (Deep || cb != 0.0);
        const double g = on ? k.gd[i] * il : 0.0, kb = on ? c.B * cb * il : 0.0;
        if (pass == 0) {
          t0[i] += 2.0 * c.D * g * an;
        } else {
          const double dil = absA * g * (Tk[i] + (on ? Tj[i] : 0.0));
          bx[i] += 2.0 * kb * anx * an + dil * anx;
          by[i] += 2.0 * kb * any * an + dil * any;
          dx[i] += kb * nx * nx;
          dy[i] += kb * ny * ny;
          sx[i] += g * nx;
          sy[i] += g * ny;
          qx[i] += g * g * nx * nx;
          qy[i] += g * g * ny * ny;
        }
      }
      return std::uint64_t{0};
    });
    for (int i = 0; i < s.length; ++i) {
      const std::ptrdiff_t cell = s.cell0 + i;
      if (pass == 0) {
        T[cell] = t0[i];
      } else {
        bound[cell] = std::max(bx[i], by[i]);
        diag_x[cell] = dx[i] + c.A * c.D * (sx[i] * sx[i] + qx[i]);
        diag_y[cell] = dy[i] + c.A * c.D * (sy[i] * sy[i] + qy[i]);
      }
    }
  }
};

template <class Pass>
void run_segments(const KernelArgs& a, Block block, const Pass& pass) {
  for (std::size_t s = block.begin; s < block.end; ++s) dispatch_segment(a.bonds, a.bonds.segments[s], pass);
}

}  // namespace

void StateBasedMaterial::precompute(const KernelArgs& a, Block block) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, DilatationPass<false>{a, c});
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double acc = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const double len = l.length[q], il = 1.0 / len;
      const BondKinematics b =
          bond_kinematics(l.xi_x[q], l.xi_y[q], len, a.fields.ux[j] - a.fields.ux[k], a.fields.uy[j] - a.fields.uy[k]);
      acc += on ? l.gd[q] * il * bond_lambda(b, len, il) * b.ext : 0.0;
    });
    a.fields.theta[l.point[p]] = c.D * acc;
  }
}

void StateBasedMaterial::force(const KernelArgs& a, Block block) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, ForcePass<false>{a, c});
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double ax = 0.0, ay = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const double len = l.length[q], il = 1.0 / len;
      const BondKinematics b =
          bond_kinematics(l.xi_x[q], l.xi_y[q], len, a.fields.ux[j] - a.fields.ux[k], a.fields.uy[j] - a.fields.uy[k]);
      if (a.damage && on && b.ext > l.ecrit[q]) {
        a.list_alive[q] = 0;
        on = false;
      }
      const double t = (c.A * l.gd[q] * il * bond_lambda(b, len, il) * (a.fields.theta[k] + a.fields.theta[j]) +
                        c.B * l.cb[q] * il * b.ext) *
                       b.inv_y;
      ax += on ? t * b.yx : 0.0;
      ay += on ? t * b.yy : 0.0;
    });
    a.fields.fx[l.point[p]] = ax;
    a.fields.fy[l.point[p]] = ay;
  }
}

void StateBasedMaterial::linear_precompute(const KernelArgs& a, Block block) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, DilatationPass<true>{a, c});
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double acc = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const double il = 1.0 / l.length[q];
      const double ext = (l.xi_x[q] * (a.fields.ux[j] - a.fields.ux[k]) + l.xi_y[q] * (a.fields.uy[j] - a.fields.uy[k])) * il;
      acc += on ? l.gd[q] * il * ext : 0.0;
    });
    a.fields.theta[l.point[p]] = c.D * acc;
  }
}

void StateBasedMaterial::linear_force(const KernelArgs& a, Block block) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, ForcePass<true>{a, c});
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double ax = 0.0, ay = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const double il = 1.0 / l.length[q], nx = l.xi_x[q] * il, ny = l.xi_y[q] * il;
      const double ext = nx * (a.fields.ux[j] - a.fields.ux[k]) + ny * (a.fields.uy[j] - a.fields.uy[k]);
      const double t = c.A * l.gd[q] * il * (a.fields.theta[k] + a.fields.theta[j]) + c.B * l.cb[q] * il * ext;
      ax += on ? t * nx : 0.0;
      ay += on ? t * ny : 0.0;
    });
    a.fields.fx[l.point[p]] = ax;
    a.fields.fy[l.point[p]] = ay;
  }
}

void StateBasedMaterial::energy_density(const KernelArgs& a, Block block, double* W) const {
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, EnergyPass{a, a_, delta_, W});
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    double acc = 0.0;
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const BondKinematics b = bond_kinematics(l.xi_x[q], l.xi_y[q], l.length[q], a.fields.ux[j] - a.fields.ux[k],
                                               a.fields.uy[j] - a.fields.uy[k]);
      acc += on ? l.cb[q] / l.length[q] * b.ext * b.ext : 0.0;
    });
    const double th = a.fields.theta[l.point[p]];
    W[l.point[p]] = a_ * th * th + delta_ * acc;
  }
}

void StateBasedMaterial::stiffness_rows(const KernelArgs& a, Block block, int pass, double* scratch, double* bound,
                                        double* diag_x, double* diag_y) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (!a.bonds.use_neighbour_list) return run_segments(a, block, RowsPass{a, c, pass, scratch, bound, diag_x, diag_y});
  const NeighbourList& l = a.bonds.list;
  const double absA = std::abs(c.A);
  for (std::size_t p = block.begin; p < block.end; ++p) {
    const std::ptrdiff_t k = l.point[p];
    double t0 = 0, bx = 0, by = 0, dx = 0, dy = 0, sx = 0, sy = 0, qx = 0, qy = 0;
    list_loop(l, p, [&](std::ptrdiff_t, std::ptrdiff_t j, std::size_t q, bool on) {
      const double il = 1.0 / l.length[q], nx = l.xi_x[q] * il, ny = l.xi_y[q] * il;
      const double anx = std::abs(nx), any = std::abs(ny), an = anx + any;
      const double g = on ? l.gd[q] * il : 0.0, kb = on ? c.B * l.cb[q] * il : 0.0;
      if (pass == 0) {
        t0 += 2.0 * c.D * g * an;
      } else {
        const double dil = absA * g * (scratch[k] + (on ? scratch[j] : 0.0));
        bx += 2.0 * kb * anx * an + dil * anx;
        by += 2.0 * kb * any * an + dil * any;
        dx += kb * nx * nx;
        dy += kb * ny * ny;
        sx += g * nx;
        sy += g * ny;
        qx += g * g * nx * nx;
        qy += g * g * ny * ny;
      }
    });
    if (pass == 0) {
      scratch[k] = t0;
    } else {
      bound[k] = std::max(bx, by);
      diag_x[k] = dx + c.A * c.D * (sx * sx + qx);
      diag_y[k] = dy + c.A * c.D * (sy * sy + qy);
    }
  }
}

}  // namespace pdsim
