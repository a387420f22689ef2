#pragma once
// Integrator plugins: explicit dynamics and static solvers (theory.md §7).  An
// integrator owns the stepping logic; the IntegratorHost it is given (the
// Simulation of pdsim run, or a test's fake) owns the model, boundary
// conditions, outputs, progress, checks and checkpoints.
#include <iosfwd>

#include "pdsim/plugin/plugin_api.hpp"

namespace pdsim {

class Model;

// Stable step of explicit dynamics, dt_stable = 2 / sqrt(lambda_max(M^-1 K))
// (theory.md §7).
struct StableStep {
  double lanczos = 0.0;     // 2 / sqrt(lambda_max), lambda_max from Lanczos on M^-1 K
  double gershgorin = 0.0;  // 2 / sqrt(max row bound / rho): always safe
  double value() const { return lanczos > 0.0 ? lanczos : gershgorin; }
};

// The services an integrator uses.  Dynamics: stable_step(), begin_dynamics()
// once, then end_of_step() after every step (step 0 is the initial state).
// Statics: iteration() per iteration, then end_statics() once.
class IntegratorHost {
 public:
  virtual ~IntegratorHost() = default;
  virtual Model& model() = 0;
  // The validated [solver] section.
  virtual const Params& solver() const = 0;
  // Whether the scene has [damage]: the nonlinear force then breaks bonds.
  virtual bool damage_enabled() const = 0;

  // Prescribed displacements (u = v t for driven layers, 0 for fixed) and
  // the traction body forces at time t.
  virtual void apply_boundary_conditions(double t) = 0;
  // Stable step of the linearised operator (theory.md §7).
  virtual StableStep stable_step() = 0;

  virtual void begin_dynamics(long steps, double dt, const StableStep& stable) = 0;
  // Returns false when the run must stop (interrupt).
  virtual bool end_of_step(long step, double t) = 0;
  // Progress of a static iteration; false when the run must stop.
  virtual bool iteration(long it, double residual, double tolerance) = 0;
  virtual void end_statics(long iterations, bool converged, double residual) = 0;

  // First step of this run (> 0 after --resume; valid after begin_dynamics).
  virtual long start_step() const = 0;
  // Throws NumericalError naming the step, point, position and field when
  // any displacement, velocity or force is NaN or infinite.
  virtual void check_finite(long step, double t) const = 0;
};

class Integrator : public PluginObject {
 public:
  virtual bool is_static() const = 0;
  // A static solver of the linearised operator (small displacements); a
  // static solver that relaxes the full bond forces (adr) is not linear:
  // its state includes geometric nonlinearity.
  virtual bool is_linear() const { return false; }
  // Static linear solvers refuse damage; explicit dynamics accepts it.
  virtual bool supports_damage() const = 0;
  virtual void run(IntegratorHost& host) = 0;
  // Integrator-private state for checkpoints (beyond u, v and bond state).
  virtual void save_state(std::ostream&) const {}
  virtual void load_state(std::istream&) {}
};

}  // namespace pdsim
