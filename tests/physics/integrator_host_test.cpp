// An integrator plugin against a fake IntegratorHost (issue 19): the
// velocity_verlet plugin, loaded as pdsim loads it, steps a small free plate
// through a host that records every call.  The plugin may rely on nothing
// but the interface; the tests check what it asks of the host and what it
// does with the answers: the number of steps, the time step, and the
// conservation of energy (theory.md §7).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/run/stable_step.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// A 20 x 10 mm steel plate without boundary conditions.
std::string free_plate(const std::string& solver) {
  return "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = 1.0e-3\nhorizon_factor = 3.0\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.02, 0.01]\n"
         "[material]\ntype = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = 7800.0\n"
         "[solver]\ntype = \"velocity_verlet\"\n" +
         solver + "[output]\nframes = false\n";
}

struct StepRecord {
  long step;
  double t;
  double energy;  // kinetic + strain after the step
};

class FakeHost final : public IntegratorHost {
 public:
  explicit FakeHost(const std::string& solver)
      : scene_(scene_from_text(free_plate(solver))),
        solver_(scene_.section("solver")),
        model_(Model::build(scene_, plugins(), ModelNeeds{true})),
        stable_(estimate_stable_step(*model_)) {}

  // The plugin, created as the registry creates it for pdsim run.
  std::shared_ptr<Integrator> integrator() const {
    return plugins().create<Integrator>(PluginKind::Integrator, "velocity_verlet", {solver_, scene_.context()});
  }

  Model& model() override { return *model_; }
  const Params& solver() const override { return solver_; }
  bool damage_enabled() const override { return false; }
  void apply_boundary_conditions(double t) override { bc_times.push_back(t); }
  StableStep stable_step() override {
    ++stable_step_calls;
    return stable_;
  }
  void begin_dynamics(long steps, double dt, const StableStep&) override {
    ++begin_calls;
    begun_steps = steps;
    begun_dt = dt;
  }
  bool end_of_step(long step, double t) override {
    const Model& m = *model_;
    double kinetic = 0.0;
    for (auto c : m.points) kinetic += m.fields.vx[c] * m.fields.vx[c] + m.fields.vy[c] * m.fields.vy[c];
    kinetic *= 0.5 * m.density * m.cell_volume();
    steps.push_back({step, t, kinetic + model_->strain_energy()});
    return true;
  }
  bool iteration(long, double, double) override {
    ADD_FAILURE() << "explicit dynamics asked for a static iteration";
    return false;
  }
  void end_statics(long, bool, double) override { ADD_FAILURE() << "explicit dynamics ended statics"; }
  long start_step() const override { return 0; }
  void check_finite(long, double) const override {}

  const StableStep& stable() const { return stable_; }

  int stable_step_calls = 0, begin_calls = 0;
  long begun_steps = -1;
  double begun_dt = 0.0;
  std::vector<double> bc_times;
  std::vector<StepRecord> steps;

 private:
  Scene scene_;
  Params solver_;
  std::unique_ptr<Model> model_;
  StableStep stable_;
};

// A smooth initial displacement, so that the plate vibrates.
void bend(Model& m) {
  for (auto c : m.points) {
    const Vec2 x = m.grid.position(c);
    m.fields.ux[c] = 1e-7 * std::sin(std::numbers::pi * x.x / 0.02);
    m.fields.uy[c] = 1e-7 * std::sin(std::numbers::pi * x.y / 0.01);
  }
}

TEST(IntegratorHost, VelocityVerletTakesTheStepsAndTheTimeStepItIsGiven) {
  FakeHost host("steps = 30\nsafety_factor = 0.5\n");
  host.integrator()->run(host);
  EXPECT_EQ(host.stable_step_calls, 1);
  EXPECT_EQ(host.begin_calls, 1);
  EXPECT_EQ(host.begun_steps, 30);
  const double dt = 0.5 * host.stable().lanczos;
  ASSERT_GT(dt, 0.0);
  EXPECT_EQ(host.begun_dt, dt);
  // Step 0 (the initial state) and each of the 30 steps, in order, at t = n dt,
  // each with the boundary conditions of its time applied before its force.
  ASSERT_EQ(host.steps.size(), 31u);
  ASSERT_EQ(host.bc_times.size(), 31u);
  for (long n = 0; n <= 30; ++n) {
    EXPECT_EQ(host.steps[n].step, n);
    EXPECT_DOUBLE_EQ(host.steps[n].t, n * dt);
    EXPECT_DOUBLE_EQ(host.bc_times[n], n * dt);
  }
}

TEST(IntegratorHost, VelocityVerletUsesGershgorinWhenAsked) {
  FakeHost host("steps = 2\nstable_step = \"gershgorin\"\n");
  host.integrator()->run(host);
  ASSERT_GT(host.stable().gershgorin, 0.0);
  EXPECT_LT(host.stable().gershgorin, host.stable().lanczos);  // the safe bound is the smaller one
  EXPECT_EQ(host.begun_dt, 0.8 * host.stable().gershgorin);
}

// end_time: steps = ceil(end_time / dt), dt shrunk so that the run ends at end_time.
TEST(IntegratorHost, VelocityVerletEndsAtEndTime) {
  FakeHost probe("steps = 1\n");
  const double dt0 = 0.8 * probe.stable().lanczos;
  const std::string end = format_real(12.5 * dt0);
  FakeHost host("end_time = " + end + "\n");
  host.integrator()->run(host);
  EXPECT_EQ(host.begun_steps, 13);
  ASSERT_EQ(host.steps.size(), 14u);
  EXPECT_NEAR(host.steps.back().t, std::stod(end), 1e-12 * std::stod(end));
  EXPECT_LE(host.begun_dt, dt0);
}

TEST(IntegratorHost, VelocityVerletRefusesATimeStepAboveTheStableOne) {
  FakeHost probe("steps = 1\n");
  FakeHost host("steps = 1\ndt = " + format_real(2.0 * probe.stable().lanczos) + "\n");
  EXPECT_THROW(host.integrator()->run(host), InputError);
  EXPECT_EQ(host.begin_calls, 0);
}

// Velocity Verlet is symplectic and of second order: on a free elastic
// plate the total energy oscillates about its initial value by O(dt^2)
// (most of it in the fast modes the free edges excite) and does not drift.
// The largest deviation over the same simulated time, with dt and dt / 2.
double worst_energy_error(double safety_factor, long steps) {
  FakeHost host("steps = " + std::to_string(steps) + "\nsafety_factor = " + format_real(safety_factor) + "\n");
  bend(host.model());
  host.integrator()->run(host);
  EXPECT_EQ(host.steps.size(), static_cast<std::size_t>(steps + 1));
  const double e0 = host.steps.front().energy;
  EXPECT_GT(e0, 0.0);
  double worst = 0.0;
  for (const auto& s : host.steps) worst = std::max(worst, std::abs(s.energy - e0) / e0);
  // The plate did move: the initial strain energy turned partly kinetic.
  const Model& m = host.model();
  double vmax = 0.0;
  for (auto c : m.points) vmax = std::max(vmax, std::abs(m.fields.vx[c]));
  EXPECT_GT(vmax, 0.0);
  return worst;
}

TEST(IntegratorHost, VelocityVerletConservesTheEnergyOfAFreePlateToSecondOrder) {
  const double coarse = worst_energy_error(0.1, 400);
  const double fine = worst_energy_error(0.05, 800);
  EXPECT_LT(coarse, 5e-3);
  EXPECT_GT(coarse / fine, 3.0);  // 4 for a second-order scheme
  EXPECT_LT(coarse / fine, 5.0);
}

}  // namespace
}  // namespace pdsim::test
