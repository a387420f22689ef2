#pragma once
// Boundary conditions as groups of points (theory.md §8).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pdsim/util/vec2.hpp"

namespace pdsim {

enum class BoundaryType { Fixed, Velocity, Traction };

// An edge of the body's bounding box.
enum class Side { Left, Right, Bottom, Top };

struct BoundaryGroup {
  std::string name;
  BoundaryType type = BoundaryType::Fixed;
  std::vector<std::ptrdiff_t> cells;
  std::optional<Side> side;  // placed by side; empty for a region
  bool constrain_x = false, constrain_y = false;
  Vec2 velocity{};         // Velocity
  Vec2 traction{};         // Traction (Pa); acts as body force traction / dx
  double ramp_time = 0.0;  // traction or velocity rises linearly from 0 over this time
  // Work done on the body so far (J): traction work, or the work of the
  // driven layers through their reaction forces.
  double work = 0.0;
  double last_power = 0.0;
  bool prescribes_motion() const { return type != BoundaryType::Traction; }
  // Fraction of the full load (traction or velocity) reached at time t.
  double ramp_scale(double t) const { return ramp_time > 0.0 && t < ramp_time ? t / ramp_time : 1.0; }
  // Time integral of ramp_scale: displacement of a driven layer per unit velocity.
  double ramp_integral(double t) const {
    if (ramp_time <= 0.0) return t;
    return t < ramp_time ? 0.5 * t * t / ramp_time : t - 0.5 * ramp_time;
  }
};

// Per-cell constraint bits.
inline constexpr unsigned char kConstrainX = 1;
inline constexpr unsigned char kConstrainY = 2;

}  // namespace pdsim
