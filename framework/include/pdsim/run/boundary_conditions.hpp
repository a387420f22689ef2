#pragma once
// The boundary conditions of a run (theory.md §8): prescribed displacements
// and velocities of fixed and driven layers, traction body forces, and the
// work the agents holding the boundaries do on the body (energy.csv).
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

 private:
  Model& model_;
  double prev_time_ = 0.0;
  bool started_ = false;
};

}  // namespace pdsim
