#pragma once
// The boundary conditions of a run (theory.md §8): prescribed displacements
// and velocities of fixed and driven layers, traction body forces, and the
// work the agents holding the boundaries do on the body (energy.csv).
#include <string>
#include <vector>

#include "pdsim/model/model.hpp"

namespace pdsim {

class BoundaryConditions {
 public:
  explicit BoundaryConditions(Model& model) : model_(model) {}

  // u = v t for driven layers (v from the ramp), 0 for fixed ones, and the
  // traction body forces, at time t.
  void apply(double t);
  // Power of the agent holding group b at time t: traction times velocity, or
  // for driven layers the reaction -f V times their velocity.
  double power(const BoundaryGroup& b, double t) const;
  // Adds to each group's work the power since the last call, trapezoidal in time.
  void accumulate_work(double t);

  // The time of the last accumulate_work() and whether there was one (checkpoints).
  double last_time() const { return prev_time_; }
  bool started() const { return started_; }
  void restore(double last_time, bool started) {
    prev_time_ = last_time;
    started_ = started;
  }

  // A body force density set by a driver (the Python module), x for every
  // cell then y: apply() starts the body force from it instead of zero.
  // Allocated on first use; the model's body force arrays must exist.
  std::vector<double>& user_body_force();
  // A new prescribed velocity for velocity boundary `name` from time t on.
  // The layer's displacement stays continuous: u = u(t) + v (D(s) - D(t)),
  // D the ramp integral, instead of u = v D(s).  InputError for a name that
  // is not a velocity boundary.
  void set_velocity(const std::string& name, Vec2 velocity, double t);

 private:
  // Where a driver changed a boundary's velocity (per group; empty: never).
  struct Rebase {
    bool active = false;
    Vec2 displacement{};    // the layer's displacement at the change
    double integral = 0.0;  // the ramp integral at the change
  };
  void apply_velocity(const BoundaryGroup& b, std::size_t index, double t);

  Model& model_;
  std::vector<double> user_body_;
  std::vector<Rebase> rebase_;
  double prev_time_ = 0.0;
  bool started_ = false;
};

}  // namespace pdsim
