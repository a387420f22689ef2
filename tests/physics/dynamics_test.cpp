// Explicit dynamics (issue "Isotropic peridynamics core"): energy balance,
// wave speed, the stable step, and the damage law's basic promises.
#include <gtest/gtest.h>

#include <cmath>

#include "pdsim/core/errors.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

const std::string kSteel = "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = 7800.0\n";

std::string pulled_plate(int nx, int ny, const std::string& solver, const std::string& extra = "") {
  return "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = 1.0e-3\nhorizon_factor = 3.0\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [" +
         format_real(nx * 1e-3) + ", " + format_real(ny * 1e-3) + "]\n[material]\n" + kSteel +
         "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-1.0, 0.0]\n"
         "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [1.0, 0.0]\n"
         "[solver]\ntype = \"velocity_verlet\"\n" +
         solver + "[output]\nframes = false\nenergy_every = 5\n" + extra;
}

using RunResult = InProcessRun;
RunResult run_scene(const std::string& text) {
  return run_in_process(text);
}

// |kinetic + strain - external work| <= 1 % of the external work throughout
// a velocity-driven run (the work of the driven layers is taken through
// their reaction forces).
TEST(Dynamics, EnergyIsBalancedWithoutDamage) {
  RunResult r = run_scene(pulled_plate(40, 20, "steps = 600\n"));
  ASSERT_EQ(r.code, 0);
  const auto& rows = r.sim->energy_rows();
  ASSERT_GT(rows.size(), 50u);
  double worst = 0.0, wmax = 0.0;
  for (const auto& row : rows) wmax = std::max(wmax, std::abs(row.external_work));
  ASSERT_GT(wmax, 0.0);
  for (const auto& row : rows) {
    if (row.external_work < 1e-3 * wmax) continue;  // the first steps, before any work is done
    worst = std::max(worst, std::abs(row.kinetic + row.strain - row.external_work) / row.external_work);
  }
  EXPECT_LT(worst, 0.01);
  // Both kinds of energy take part: waves early on, strain at the end.
  double kinetic_share = 0.0;
  for (const auto& row : rows) {
    if (row.external_work > 1e-3 * wmax) kinetic_share = std::max(kinetic_share, row.kinetic / row.external_work);
  }
  EXPECT_GT(kinetic_share, 0.05);
  EXPECT_GT(rows.back().strain, 0.5 * rows.back().external_work);
}

// Position of the front where v_x along the centre row crosses half the
// driving velocity, searched from the far end.
double front_position(Model& m, double v) {
  const int j = m.grid.ny() / 2;
  for (int i = m.grid.nx() - 1; i > 0; --i) {
    const auto a = m.grid.index(i - 1, j), b = m.grid.index(i, j);
    if (!m.grid.exists(a) || !m.grid.exists(b)) continue;
    if (m.fields.vx[a] >= 0.5 * v && m.fields.vx[b] < 0.5 * v) {
      const double t = (m.fields.vx[a] - 0.5 * v) / (m.fields.vx[a] - m.fields.vx[b]);
      return m.grid.position(a).x + t * m.grid.dx();
    }
  }
  return std::nan("");
}

// A P-wave front travels at the speed the model predicts: the long-wave
// speed sqrt(R11 / rho) of the plane (the front on the centre line of a
// wide plate, before the release waves from the free edges reach it),
// within 5 %.  The front is where v_x crosses half the driving velocity;
// its speed comes from two runs of different length.
TEST(Dynamics, PWaveFrontTravelsAtTheModelsSpeed) {
  auto scene = [](long steps) {
    return "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = 1.0e-3\nhorizon_factor = 3.0\n"
           "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.2, 0.12]\n[material]\n" +
           kSteel +
           "[[boundary]]\nname = \"push\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [0.1, 0.0]\n"
           "components = [\"x\"]\n[solver]\ntype = \"velocity_verlet\"\ndt = 5.0e-8\nsteps = " +
           std::to_string(steps) + "\n[output]\nframes = false\n";
  };
  RunResult a = run_scene(scene(250));
  RunResult b = run_scene(scene(500));
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  const double xa = front_position(a.sim->model(), 0.1), xb = front_position(b.sim->model(), 0.1);
  ASSERT_TRUE(std::isfinite(xa) && std::isfinite(xb));
  const double speed = (xb - xa) / (250 * 5.0e-8);
  const Stiffness R = a.sim->model().material->stiffness(0);
  const double c = std::sqrt(R.R11 / 7800.0);
  EXPECT_NEAR(speed / c, 1.0, 0.05) << "front speed " << speed << " m/s, model " << c << " m/s";
}

// A configured dt above the stable step is refused, naming both numbers;
// an unset dt is a safe fraction of it.
TEST(Dynamics, TimeStepAboveTheStableStepIsRefused) {
  RunResult probe = run_scene(pulled_plate(20, 10, "steps = 1\n"));
  ASSERT_EQ(probe.code, 0);
  const double stable = probe.sim->summary().dt_stable;
  EXPECT_NEAR(probe.sim->summary().dt / stable, 0.8, 1e-12);     // the default safety factor
  EXPECT_LT(probe.sim->summary().dt_stable_gershgorin, stable);  // the Gershgorin bound is the safe side
  try {
    run_scene(pulled_plate(20, 10, "steps = 1\ndt = " + format_real(1.5 * stable) + "\n"));
    FAIL() << "dt above the stable step was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(format_sig(1.5 * stable)), std::string::npos) << msg;
    EXPECT_NE(msg.find(format_sig(stable)), std::string::npos) << msg;
    EXPECT_NE(msg.find("solver.dt"), std::string::npos) << msg;
  }
}

// The Lanczos estimate is close to the true stability limit: 0.95 of it
// stays bounded, 1.1 of it blows up (exit 3 via allow_unstable).
TEST(Dynamics, LanczosStepIsTheRealLimit) {
  RunResult probe = run_scene(pulled_plate(20, 10, "steps = 1\n"));
  const double stable = probe.sim->summary().dt_stable;
  RunResult ok = run_scene(pulled_plate(20, 10, "steps = 3000\ndt = " + format_real(0.95 * stable) + "\n"));
  EXPECT_EQ(ok.code, 0);
  EXPECT_THROW(
      run_scene(pulled_plate(20, 10, "steps = 3000\nallow_unstable = true\ndt = " + format_real(1.1 * stable) + "\n")),
      NumericalError);
}

const std::string kBrittle = "[damage]\ntype = \"critical_stretch\"\ncritical_stretch = 0.002\n";

// Bonds never heal: after the pull is undone every broken bond stays broken.
TEST(Dynamics, BrokenBondsStayBroken) {
  auto m = model_from_text(pulled_plate(20, 10, "steps = 0\n", kBrittle), true);
  for (auto c : m->points) m->fields.ux[c] = 0.01 * m->grid.position(c).x;  // 1 % strain: beyond s0
  m->internal_force(true);
  std::size_t broken = 0, inter = 0;
  m->broken_bond_counts(broken, inter);
  ASSERT_GT(broken, 0u);
  for (auto c : m->points) m->fields.ux[c] = 0.0;
  m->internal_force(true);
  std::size_t after = 0;
  m->broken_bond_counts(after, inter);
  EXPECT_EQ(after, broken);
  // and a broken bond carries no force: compress everything, the damaged
  // body resists less than the intact one.
  auto intact = model_from_text(pulled_plate(20, 10, "steps = 0\n", kBrittle), true);
  double f_damaged = 0.0, f_intact = 0.0;
  for (auto c : m->points) m->fields.ux[c] = intact->fields.ux[c] = -1e-4 * m->grid.position(c).x;
  m->internal_force(false);
  intact->internal_force(false);
  for (auto c : m->points) {
    f_damaged += std::abs(m->fields.fx[c]);
    f_intact += std::abs(intact->fields.fx[c]);
  }
  EXPECT_LT(f_damaged, f_intact);
}

// A pre-crack's bonds count as broken from t = 0: the points beside it have
// damage, and no force crosses it.
TEST(Dynamics, PreCrackedBondsCountAsBroken) {
  const std::string crack = "[[crack]]\nfrom = [0.011, 0.0]\nto = [0.011, 0.0101]\n";  // between columns 10 and 11
  auto m = model_from_text(pulled_plate(20, 10, "steps = 0\n", crack), true);
  ASSERT_TRUE(m->bonds.has_bond_state);
  const auto phi = m->damage_index();
  auto at = [&](double x, double y) {  // the point at (x, y)
    for (auto c : m->points) {
      if (norm(m->grid.position(c) - Vec2{x, y}) < 1e-6) return c;
    }
    return std::ptrdiff_t{-1};
  };
  const auto left = at(0.0105, 0.0055), right = at(0.0115, 0.0055), far = at(0.0035, 0.0055);
  EXPECT_GT(phi[left], 0.2);
  EXPECT_GT(phi[right], 0.2);
  EXPECT_EQ(phi[far], 0.0);
  // Pull the right half away rigidly: nothing reaches the left half.
  for (auto c : m->points) m->fields.ux[c] = m->grid.position(c).x > 0.011 ? 1e-5 : 0.0;
  m->internal_force(false);
  for (auto c : m->points) {
    const Vec2 x = m->grid.position(c);
    if (x.x < 0.011 && x.y < 0.0101 - 4e-3) {  // beside the crack, beyond the reach of bonds around its tip
      EXPECT_EQ(m->fields.fx[c], 0.0);
    }
  }
  std::size_t broken = 0, inter = 0;
  m->broken_bond_counts(broken, inter);
  EXPECT_EQ(broken, 0u);  // pre-cracks do not count as bonds broken during the run
}

// Bond-based energy release: breaking every bond across a straight line at
// s0 costs Gc (theory.md §3.3): sum over the bonds crossing a unit length of the
// line of their energy 1/2 c' s0^2 |xi| V_k V_j, per unit crack area.
TEST(Dynamics, BondBasedCriticalStretchReleasesGc) {
  for (const char* plane : {"stress", "strain"}) {
    const std::string text =
        std::string("[scene]\nplane = \"") + plane +
        "\"\nthickness = 1.0e-3\n[lattice]\nspacing = 1.0e-3\nhorizon_factor = 3.0\n"
        "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.02, 0.02]\n[material]\ntype = \"bb_isotropic\"\n"
        "youngs_modulus = 70e9\ndensity = 2700.0\nenergy_release_rate = 1000.0\n[damage]\ntype = \"critical_stretch\"\n"
        "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
    auto m = model_from_text(text);
    const Stencil& st = m->bonds.stencil;
    const double ones[1] = {1.0};
    const double c = m->material->bond_constant(0.0, m->context.horizon, 0, 0, ones),
                 s0 = m->material->critical_stretch(0.0, 0, 0);
    const double dx = m->grid.dx(), h = m->context.thickness, V = dx * dx * h;
    // Bonds of offset (di, dj), di > 0, cross a vertical line di times per row.
    double energy_per_row = 0.0;
    for (int o = 0; o < st.size(); ++o) {
      if (st.di[o] <= 0) continue;
      energy_per_row += st.di[o] * 0.5 * c * st.volume_factor[o] * s0 * s0 * st.length[o] * V * V;
    }
    const double gc = energy_per_row / (dx * h);
    EXPECT_NEAR(gc / 1000.0, 1.0, 0.05) << plane;
  }
}

}  // namespace
}  // namespace pdsim::test
