#include "pdsim/run/boundary_conditions.hpp"

namespace pdsim {

void BoundaryConditions::apply(double t) {
  Model& m = model_;
  Fields& f = m.fields;
  const double dx = m.grid.dx();
  if (!f.bx.empty()) {
    for (const auto& b : m.boundaries) {
      if (b.type != BoundaryType::Traction) continue;
      for (auto c : b.cells) f.bx[c] = f.by[c] = 0.0;
    }
  }
  for (const auto& b : m.boundaries) {
    switch (b.type) {
      case BoundaryType::Fixed:
        for (auto c : b.cells) {
          if (b.constrain_x) f.ux[c] = 0.0;
          if (b.constrain_y) f.uy[c] = 0.0;
        }
        break;
      case BoundaryType::Velocity: {
        const double s = b.ramp_scale(t), d = b.ramp_integral(t);
        for (auto c : b.cells) {
          if (b.constrain_x) {
            f.ux[c] = b.velocity.x * d;
            if (!f.vx.empty()) f.vx[c] = b.velocity.x * s;
          }
          if (b.constrain_y) {
            f.uy[c] = b.velocity.y * d;
            if (!f.vy.empty()) f.vy[c] = b.velocity.y * s;
          }
        }
        break;
      }
      case BoundaryType::Traction: {
        const double s = b.ramp_scale(t) / dx;  // body force traction / dx (theory.md §8)
        for (auto c : b.cells) {
          f.bx[c] += s * b.traction.x;
          f.by[c] += s * b.traction.y;
        }
        break;
      }
    }
  }
}

double BoundaryConditions::power(const BoundaryGroup& b, double t) const {
  const Model& m = model_;
  const Fields& f = m.fields;
  const double V = m.cell_volume();
  double p = 0.0;
  if (b.type == BoundaryType::Traction) {
    const double s = b.ramp_scale(t) / m.grid.dx();
    for (auto c : b.cells) p += V * s * (b.traction.x * f.vx[c] + b.traction.y * f.vy[c]);
  } else if (b.type == BoundaryType::Velocity) {
    // The driven layers do work through their reaction forces: the agent
    // holding them applies -f V.
    const double s = b.ramp_scale(t);
    for (auto c : b.cells) {
      if (b.constrain_x) p -= V * f.fx[c] * b.velocity.x * s;
      if (b.constrain_y) p -= V * f.fy[c] * b.velocity.y * s;
    }
  }
  return p;
}

void BoundaryConditions::accumulate_work(double t) {
  for (auto& b : model_.boundaries) {
    const double p = power(b, t);
    if (started_) b.work += 0.5 * (b.last_power + p) * (t - prev_time_);
    b.last_power = p;
  }
  prev_time_ = t;
  started_ = true;
}

}  // namespace pdsim
