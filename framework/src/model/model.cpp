#include "pdsim/model/model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>

#include <omp.h>

namespace pdsim {

std::size_t Fields::bytes() const {
  return sizeof(double) * (ux.size() + uy.size() + vx.size() + vy.size() + fx.size() + fy.size() + theta.size() +
                           htheta[0].size() + htheta[1].size() + htheta[2].size() + bx.size() + by.size());
}

std::size_t BondCoefficients::bytes() const {
  std::size_t n = 0;
  for (int c = 0; c < kChannelCount; ++c) n += table[c].size() + shallow[c].size();
  return sizeof(double) * (n + pool.size() + critical_floor.size()) + sizeof(BondPiece) * pieces.size();
}

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::Stiffness: return "stiffness";
    case Channel::Dilatation: return "dilatation";
    case Channel::CriticalExtension: return "critical_extension";
  }
  return "?";
}

std::size_t NeighbourList::bytes() const {
  std::size_t coefs = 0;
  for (const auto& c : ch) coefs += c.size();
  return sizeof(std::ptrdiff_t) * (point.size() + neighbour.size()) + sizeof(std::size_t) * begin.size() +
         sizeof(int) * offset.size() +
         sizeof(double) * (xi_x.size() + xi_y.size() + length.size() + weight.size() + coefs) + alive.size();
}

double PointWeights::h_bound(std::ptrdiff_t c) const {
  return std::abs(h[0][c]) + std::sqrt(h[1][c] * h[1][c] + h[2][c] * h[2][c]);
}

bool PointWeights::same(std::ptrdiff_t a, std::ptrdiff_t b) const {
  for (const auto& v : h) {
    if (!v.empty() && v[a] != v[b]) return false;
  }
  for (const auto& v : g) {
    if (!v.empty() && v[a] != v[b]) return false;
  }
  return true;
}

std::size_t PointWeights::bytes() const {
  std::size_t n = 0;
  for (const auto& v : h) n += v.size();
  for (const auto& v : g) n += v.size();
  return sizeof(double) * n;
}

std::size_t BondSystem::bond_state_bytes() const {
  return sizeof(std::uint64_t) * alive.size() + list.alive.size();
}

std::size_t BondSystem::bond_data_bytes() const {
  return coef.bytes() + list.bytes() + bond_state_bytes() + segments.size() * sizeof(Segment) + weights.bytes();
}

double bond_correction(double gx_k, double gy_k, double gx_j, double gy_j, double nx, double ny) {
  const double gx = 0.5 * (gx_k + gx_j), gy = 0.5 * (gy_k + gy_j);
  const double a = nx / gx, b = ny / gy;
  return 1.0 / std::sqrt(a * a + b * b);
}

KernelArgs Model::kernel_args(FieldView view, bool test_damage) {
  if (view.theta && !fields.htheta[0].empty()) {
    for (int i = 0; i < 3; ++i) view.htheta[i] = fields.htheta[i].data();
  }
  KernelArgs a{bonds, bonds.alive.empty() ? nullptr : bonds.alive.data(),
               bonds.list.alive.empty() ? nullptr : bonds.list.alive.data(), view, test_damage && bonds.has_bond_state};
  a.near_critical = bonds.near_critical.empty() ? nullptr : bonds.near_critical.data();
  return a;
}

namespace {
double* data_or_null(std::vector<double>& v) {
  return v.empty() ? nullptr : v.data();
}
}  // namespace

std::array<double*, 4> Model::dilatations() {
  return {data_or_null(fields.theta), data_or_null(fields.htheta[0]), data_or_null(fields.htheta[1]),
          data_or_null(fields.htheta[2])};
}

// Runs phase one for every block, then phase two for every block, over the
// OpenMP threads.  An exception thrown by a plugin inside a block is carried
// out of the parallel region and rethrown here, with the plugin still loaded.
// On a subdomain the ghosts of what phase one wrote (`between`) are
// refreshed between the phases, by the main thread alone (MPI is funneled),
// and by every rank even after a failure here, so that none waits.
template <class Phase1, class Phase2>
void Model::two_phase(Phase1&& first, Phase2&& second, std::span<double* const> between) {
  std::exception_ptr error;
  std::mutex error_mutex;
  const long nblocks = static_cast<long>(blocks_.size());
  auto guarded = [&](auto& phase, long b) {
    try {
      phase(blocks_[b]);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  if (subdomain.split()) {
#pragma omp parallel for schedule(dynamic, 1)
    for (long b = 0; b < nblocks; ++b) guarded(first, b);
    refresh_ghosts(between);
#pragma omp parallel for schedule(dynamic, 1)
    for (long b = 0; b < nblocks; ++b) guarded(second, b);
    if (error) std::rethrow_exception(error);
    return;
  }
#pragma omp parallel
  {
#pragma omp for schedule(dynamic, 1)
    for (long b = 0; b < nblocks; ++b) {
      try {
        first(blocks_[b]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (long b = 0; b < nblocks; ++b) {
      try {
        second(blocks_[b]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

void Model::internal_force(bool test_damage) {
  const auto t0 = std::chrono::steady_clock::now();
  FieldView view{fields.ux.data(), fields.uy.data(), fields.fx.data(), fields.fy.data(),
                 fields.theta.empty() ? nullptr : fields.theta.data()};
  refresh_ghosts(std::array<double*, 2>{fields.ux.data(), fields.uy.data()});
  const KernelArgs args = kernel_args(view, test_damage);
  const Material& mat = *material;
  two_phase([&](Block b) { mat.precompute(args, b); }, [&](Block b) { mat.force(args, b); }, dilatations());
  ++force_evaluations_;
  force_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Model::linear_force(const double* ux, const double* uy, double* fx, double* fy) {
  const auto t0 = std::chrono::steady_clock::now();
  FieldView view{ux, uy, fx, fy, fields.theta.empty() ? nullptr : fields.theta.data()};
  // The caller's displacement arrays span the grid: their ghost rows are
  // this rank's to fill.
  refresh_ghosts(std::array<double*, 2>{const_cast<double*>(ux), const_cast<double*>(uy)});
  const KernelArgs args = kernel_args(view, false);
  const Material& mat = *material;
  two_phase([&](Block b) { mat.linear_precompute(args, b); }, [&](Block b) { mat.linear_force(args, b); },
            dilatations());
  ++linear_evaluations_;
  linear_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Model::energy_density(std::vector<double>& W) {
  W.assign(grid.cells(), 0.0);
  FieldView view{fields.ux.data(), fields.uy.data(), nullptr, nullptr,
                 fields.theta.empty() ? nullptr : fields.theta.data()};
  refresh_ghosts(std::array<double*, 2>{fields.ux.data(), fields.uy.data()});
  const KernelArgs args = kernel_args(view, false);
  const Material& mat = *material;
  double* out = W.data();
  two_phase([&](Block b) { mat.precompute(args, b); }, [&](Block b) { mat.energy_density(args, b, out); },
            dilatations());
}

double Model::strain_energy() {
  std::vector<double> W;
  energy_density(W);
  return sums.sum(grid, points, [&](std::ptrdiff_t c) { return W[c]; }) * cell_volume();
}

void Model::stiffness_rows(std::vector<double>& bound, std::vector<double>& diag_x, std::vector<double>& diag_y) {
  std::vector<double> scratch(grid.cells(), 0.0);
  bound.assign(grid.cells(), 0.0);
  diag_x.assign(grid.cells(), 0.0);
  diag_y.assign(grid.cells(), 0.0);
  FieldView view{fields.ux.data(), fields.uy.data(), nullptr, nullptr, nullptr};
  const KernelArgs args = kernel_args(view, false);
  const Material& mat = *material;
  two_phase(
      [&](Block b) { mat.stiffness_rows(args, b, 0, scratch.data(), bound.data(), diag_x.data(), diag_y.data()); },
      [&](Block b) { mat.stiffness_rows(args, b, 1, scratch.data(), bound.data(), diag_x.data(), diag_y.data()); },
      std::array<double*, 4>{scratch.data(), bound.data(), diag_x.data(), diag_y.data()});
}

// Calls fn(k, j, offset or -1, alive) for every existing bond of every point.
template <class Fn>
static void for_each_bond_state(const Model& m, Fn&& fn) {
  const BondSystem& b = m.bonds;
  const Stencil& st = b.stencil;
  if (b.use_neighbour_list) {
    const NeighbourList& l = b.list;
    for (std::size_t p = 0; p < l.point.size(); ++p) {
      for (std::size_t q = l.begin[p]; q < l.begin[p + 1]; ++q)
        fn(l.point[p], l.neighbour[q], l.weight[q], l.alive[q] != 0);
    }
    return;
  }
  for (const auto& s : b.segments) {
    for (int o = 0; o < st.size(); ++o) {
      for (int i = 0; i < s.length; ++i) {
        const std::ptrdiff_t k = s.cell0 + i, j = k + st.lin[o];
        if (!m.grid.exists(j) || m.hidden_bonds.hidden(k, o)) continue;  // never existed
        const std::uint64_t word = b.alive[s.bits + static_cast<std::size_t>(o) * s.words + i / 64];
        fn(k, j, st.weight[o], ((word >> (i % 64)) & 1u) != 0);
      }
    }
  }
}

std::vector<double> Model::damage_index() const {
  std::vector<double> phi(grid.cells(), 0.0);
  if (!bonds.has_bond_state) return phi;
  std::vector<double> alive(grid.cells(), 0.0);
  for_each_bond_state(*this, [&](std::ptrdiff_t k, std::ptrdiff_t, double w, bool on) {
    if (on) alive[k] += w;
  });
  for (auto k : points) {
    const double w0 = bonds.family_weight[k];
    phi[k] = w0 > 0.0 ? 1.0 - alive[k] / w0 : 0.0;
  }
  return phi;
}

void Model::broken_bond_counts(std::size_t& broken, std::size_t& intergranular) const {
  broken = intergranular = 0;
  if (!bonds.has_bond_state) return;
  // Pre-cracked bonds are dead from the start and do not count (issue: the
  // intergranular fraction is over bonds that broke during the run).
  std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>> pre;
  for (const auto& [k, o] : precracked) pre.push_back({k, k + bonds.stencil.lin[o]});
  std::sort(pre.begin(), pre.end());
  for_each_bond_state(*this, [&](std::ptrdiff_t k, std::ptrdiff_t j, double, bool on) {
    if (on || std::binary_search(pre.begin(), pre.end(), std::pair<std::ptrdiff_t, std::ptrdiff_t>{k, j})) return;
    ++broken;
    if (grain_of(k) != grain_of(j)) ++intergranular;
  });
}

std::size_t Model::point_bytes() const {
  return fields.bytes() + grid.cells() * (sizeof(std::uint8_t) + sizeof(unsigned char)) + grain.size() * sizeof(int) +
         no_fail.size() + bonds.family_weight.size() * sizeof(double);
}

}  // namespace pdsim
