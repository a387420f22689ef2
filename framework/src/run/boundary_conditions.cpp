#include "pdsim/run/boundary_conditions.hpp"

#include <algorithm>

#include "pdsim/core/errors.hpp"

namespace pdsim {

void BoundaryConditions::apply(double t) {
  Model& m = model_;
  Fields& f = m.fields;
  const double dx = m.grid.dx();
  if (!user_body_.empty()) {
    const std::size_t n = m.grid.cells();
    std::copy(user_body_.begin(), user_body_.begin() + n, f.bx.begin());
    std::copy(user_body_.begin() + n, user_body_.end(), f.by.begin());
  } else if (!f.bx.empty()) {
    for (const auto& b : m.boundaries) {
      if (b.type != BoundaryType::Traction) continue;
      for (auto c : b.cells) f.bx[c] = f.by[c] = 0.0;
    }
  }
  for (std::size_t i = 0; i < m.boundaries.size(); ++i) {
    const BoundaryGroup& b = m.boundaries[i];
    switch (b.type) {
      case BoundaryType::Fixed:
        for (auto c : b.cells) {
          if (b.constrain_x) f.ux[c] = 0.0;
          if (b.constrain_y) f.uy[c] = 0.0;
        }
        break;
      case BoundaryType::Velocity: apply_velocity(b, i, t); break;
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

void BoundaryConditions::apply_velocity(const BoundaryGroup& b, std::size_t index, double t) {
  Fields& f = model_.fields;
  const double s = b.ramp_scale(t), d = b.ramp_integral(t);
  // The scene's own u = v D(t) unless a driver changed the velocity: the
  // same expression as ever, so that runs without a change stay bitwise.
  const bool rebased = index < rebase_.size() && rebase_[index].active;
  const Vec2 u0 = rebased ? rebase_[index].displacement : Vec2{};
  const double d0 = rebased ? rebase_[index].integral : 0.0;
  for (auto c : b.cells) {
    if (b.constrain_x) {
      f.ux[c] = rebased ? u0.x + b.velocity.x * (d - d0) : b.velocity.x * d;
      if (!f.vx.empty()) f.vx[c] = b.velocity.x * s;
    }
    if (b.constrain_y) {
      f.uy[c] = rebased ? u0.y + b.velocity.y * (d - d0) : b.velocity.y * d;
      if (!f.vy.empty()) f.vy[c] = b.velocity.y * s;
    }
  }
}

std::vector<double>& BoundaryConditions::user_body_force() {
  // Zero to start: the tractions' share is added by apply(), not kept here.
  if (user_body_.empty()) user_body_.assign(2 * model_.grid.cells(), 0.0);
  return user_body_;
}

void BoundaryConditions::set_velocity(const std::string& name, Vec2 velocity, double t) {
  auto& groups = model_.boundaries;
  std::string names;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    BoundaryGroup& b = groups[i];
    if (b.type == BoundaryType::Velocity) names += (names.empty() ? "" : ", ") + b.name;
    if (b.name != name) continue;
    if (b.type != BoundaryType::Velocity) {
      throw InputError("boundary '" + name + "' is not a velocity boundary; only those have a prescribed velocity");
    }
    if (rebase_.size() < groups.size()) rebase_.resize(groups.size());
    Rebase& r = rebase_[i];
    const double d = b.ramp_integral(t);
    const Vec2 u0 = r.active ? r.displacement : Vec2{};
    const double d0 = r.active ? r.integral : 0.0;
    r.displacement = {u0.x + b.velocity.x * (d - d0), u0.y + b.velocity.y * (d - d0)};
    r.integral = d;
    r.active = true;
    b.velocity = velocity;
    return;
  }
  throw InputError("no boundary named '" + name + "'" +
                   (names.empty() ? std::string(" (this scene has no velocity boundary)")
                                  : " (velocity boundaries: " + names + ")"));
}

double BoundaryConditions::power(const BoundaryGroup& b, double t) const {
  const Model& m = model_;
  const Fields& f = m.fields;
  const double V = m.cell_volume();
  if (b.type == BoundaryType::Traction) {
    const double s = b.ramp_scale(t) / m.grid.dx();
    return m.sums.sum(m.grid, b.cells,
                      [&](std::ptrdiff_t c) { return V * s * (b.traction.x * f.vx[c] + b.traction.y * f.vy[c]); });
  }
  if (b.type == BoundaryType::Velocity) {
    // The driven layers do work through their reaction forces: the agent
    // holding them applies -f V.
    const double s = b.ramp_scale(t);
    return -m.sums.sum(m.grid, b.cells, [&](std::ptrdiff_t c) {
      return (b.constrain_x ? V * f.fx[c] * b.velocity.x * s : 0.0) +
             (b.constrain_y ? V * f.fy[c] * b.velocity.y * s : 0.0);
    });
  }
  return 0.0;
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
