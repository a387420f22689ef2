// velocity_verlet: explicit dynamics (theory.md §7).
//   v(n+1/2) = v(n) + dt/2 a(n),  u(n+1) = u(n) + dt v(n+1/2),
//   a(n+1) = (f(u(n+1)) + b(n+1)) / rho,  v(n+1) = v(n+1/2) + dt/2 a(n+1)
// Prescribed components follow their boundary condition.  A configured dt
// above the stable step is refused (both numbers are printed) unless
// allow_unstable is set; an unset dt is safety_factor times the stable step.
// The length of the run is either `steps` or `end_time` (exactly one): with
// end_time, steps = ceil(end_time / dt), and an unset dt is shrunk to
// end_time / steps so that the run ends at end_time exactly; a configured dt
// is kept and the run stops at the first step that reaches end_time
// (t = steps dt >= end_time).  Runs of different materials, whose stable
// steps differ, then end at the same time (theory.md §7).
#include <algorithm>
#include <cmath>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

class VelocityVerlet final : public Integrator {
 public:
  explicit VelocityVerlet(const PluginArgs& args) : params_(args.params) {}
  bool is_static() const override { return false; }
  bool supports_damage() const override { return true; }

  void run(IntegratorHost& host) override {
    Model& m = host.model();
    const StableStep stable = host.stable_step();
    const bool gershgorin = params_.string("stable_step") == "gershgorin";
    const double dt_stable = gershgorin ? stable.gershgorin : stable.value();
    double dt = dt_stable * params_.real("safety_factor");
    if (params_.has("dt")) {
      dt = params_.real("dt");
      if (dt > dt_stable && !params_.boolean("allow_unstable")) {
        params_.fail("dt", "dt = " + format_sig(dt) + " s exceeds the stable step " + format_sig(dt_stable) +
                               " s of this lattice (theory.md §7); use dt <= " + format_sig(dt_stable) +
                               " s, leave dt unset for " + format_sig(dt_stable * params_.real("safety_factor")) +
                               " s, or set solver.allow_unstable = true to run it on purpose");
      }
    }
    long steps = 0;
    if (params_.has("end_time")) {
      const double end = params_.real("end_time");
      steps = std::max<long>(1, static_cast<long>(std::ceil(end / dt * (1.0 - 1e-12))));
      if (!params_.has("dt")) dt = end / static_cast<double>(steps);
    } else {
      steps = params_.integer("steps");
    }
    host.begin_dynamics(steps, dt, stable);

    const bool damage = host.damage_enabled();
    Fields& f = m.fields;
    const double half = 0.5 * dt / m.density;
    const bool body = !f.bx.empty();
    const long first = host.start_step();
    if (first == 0) {
      host.apply_boundary_conditions(0.0);
      m.internal_force(damage);
      if (!host.end_of_step(0, 0.0)) return;
    } else {
      host.apply_boundary_conditions(first * dt);  // restores body forces; u, v, f come from the checkpoint
    }
    for (long n = first + 1; n <= steps; ++n) {
      for (auto c : m.points) {
        const unsigned char fixed = m.constrained[c];
        if (!(fixed & kConstrainX)) {
          f.vx[c] += half * (f.fx[c] + (body ? f.bx[c] : 0.0));
          f.ux[c] += dt * f.vx[c];
        }
        if (!(fixed & kConstrainY)) {
          f.vy[c] += half * (f.fy[c] + (body ? f.by[c] : 0.0));
          f.uy[c] += dt * f.vy[c];
        }
      }
      const double t = n * dt;
      host.apply_boundary_conditions(t);
      m.internal_force(damage);
      for (auto c : m.points) {
        const unsigned char fixed = m.constrained[c];
        if (!(fixed & kConstrainX)) f.vx[c] += half * (f.fx[c] + (body ? f.bx[c] : 0.0));
        if (!(fixed & kConstrainY)) f.vy[c] += half * (f.fy[c] + (body ? f.by[c] : 0.0));
      }
      if (!host.end_of_step(n, t)) return;
    }
  }

 private:
  Params params_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Integrator;
  d.name = "velocity_verlet";
  d.description = "explicit dynamics, velocity Verlet, with the stable step from the lattice (theory.md §7)";
  Schema& s = d.schema;
  s.integer("steps").at_least(0).with_doc("number of time steps (or end_time; exactly one of the two)");
  s.real("end_time")
      .with_unit("s")
      .positive()
      .with_doc("simulated time: steps = ceil(end_time / dt); an unset dt is shrunk so that the run ends at end_time");
  s.real("dt").with_unit("s").positive().with_doc("time step (default: safety_factor * stable step)");
  s.real("safety_factor")
      .with_unit("1")
      .positive()
      .at_most(1.0)
      .with_default(0.8)
      .with_doc("fraction of the stable step used when dt is unset");
  s.boolean("allow_unstable")
      .with_default(false)
      .with_doc("accept a dt above the stable step (studies of instability; blow-ups still stop the run)");
  s.string("stable_step")
      .one_of({"lanczos", "gershgorin"})
      .with_default(std::string("lanczos"))
      .with_doc("estimate of the stable step: Lanczos (sharp) or Gershgorin (safe, smaller)");
  d.check = [](const PluginArgs& a, Diagnostics& diag) {
    const bool steps = a.params.has("steps"), end = a.params.has("end_time");
    if (steps == end) {
      a.params.error(diag, steps ? "end_time" : "steps",
                     steps ? "give either steps or end_time, not both"
                           : "the length of the run is missing: give steps (a number of time steps) or end_time (s)");
    }
  };
  d.create = [](const PluginArgs& a) { return std::make_unique<VelocityVerlet>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
