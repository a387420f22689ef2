// Test plugin library: integrator "test_faulty", explicit dynamics that goes
// wrong on purpose at step `at_step`, in one of the ways `fault` names:
//   "throw"              throws std::runtime_error from its step;
//   "nan_displacement"   sets ux = NaN at point `point` (index into the points);
//   "inf_velocity"       sets vy = +Inf there;
//   "nan_force"          sets fx = NaN there.
// Until then it takes steps of a plain explicit scheme (u += dt v, with the
// internal force evaluated every step), so outputs and checkpoints behave as
// in a real run.  The host must stop the run with the step, the point, its
// position and the field (NaN/Inf, exit 3) or name this plugin (a throw).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/model/model.hpp"

namespace {

class FaultyIntegrator final : public pdsim::Integrator {
 public:
  explicit FaultyIntegrator(const pdsim::PluginArgs& args) : params_(args.params) {}
  bool is_static() const override { return false; }
  bool supports_damage() const override { return true; }

  void run(pdsim::IntegratorHost& host) override {
    pdsim::Model& m = host.model();
    pdsim::Fields& f = m.fields;
    const long steps = params_.integer("steps");
    const long at = params_.integer("at_step");
    const std::string fault = params_.string("fault");
    const auto point = static_cast<std::size_t>(params_.integer("point"));
    if (point >= m.points.size())
      params_.fail("point", "there are only " + std::to_string(m.points.size()) + " points");
    const std::ptrdiff_t c = m.points[point];
    const pdsim::StableStep stable = host.stable_step();
    const double dt = 0.1 * stable.value();
    host.begin_dynamics(steps, dt, stable);
    for (long n = host.start_step(); n <= steps; ++n) {
      if (n > 0) {
        for (auto p : m.points) {
          f.ux[p] += dt * f.vx[p];
          f.uy[p] += dt * f.vy[p];
        }
      }
      host.apply_boundary_conditions(n * dt);
      m.internal_force(host.damage_enabled());
      if (n == at) {
        if (fault == "throw") throw std::runtime_error("deliberate failure in step " + std::to_string(n));
        if (fault == "nan_displacement") f.ux[c] = std::numeric_limits<double>::quiet_NaN();
        if (fault == "inf_velocity") f.vy[c] = std::numeric_limits<double>::infinity();
        if (fault == "nan_force") f.fx[c] = std::numeric_limits<double>::quiet_NaN();
      }
      if (!host.end_of_step(n, n * dt)) return;
    }
  }

 private:
  pdsim::Params params_;
};

void register_plugins(pdsim::Registrar& r) {
  pdsim::PluginDescriptor d;
  d.kind = pdsim::PluginKind::Integrator;
  d.name = "test_faulty";
  d.description = "test plugin: explicit steps that fail on purpose at one step";
  pdsim::Schema& s = d.schema;
  s.integer("steps").at_least(0).make_required().with_doc("number of steps");
  s.integer("at_step").at_least(0).with_default(std::int64_t{3}).with_doc("the step that fails");
  s.integer("point").at_least(0).with_default(std::int64_t{0}).with_doc("index of the point that gets the bad value");
  s.string("fault")
      .one_of({"throw", "nan_displacement", "inf_velocity", "nan_force"})
      .with_default(std::string("throw"))
      .with_doc("how the step fails");
  d.create = [](const pdsim::PluginArgs& a) { return std::make_unique<FaultyIntegrator>(a); };
  r.add(std::move(d));
}

}  // namespace

PDSIM_PLUGIN(register_plugins)
