#pragma once
// Scene-wide facts every plugin may need at set-up (theory.md §1).  A
// plugin reads its own section from the validated table it is given; what
// it needs from other sections is here as a typed fact, so that no plugin
// depends on how another section is written.
#include <string>

namespace pdsim {

enum class Plane { Stress, Strain };

struct SceneContext {
  std::string scene_file;
  Plane plane = Plane::Stress;
  double thickness = 1.0;       // h
  double spacing = 1.0;         // dx
  double horizon_factor = 3.0;  // m
  double horizon = 3.0;         // delta = m dx
  bool damage_enabled = false;
  // [damage] critical_stretch given: the damage law fixes s0 directly, so a
  // material needs no fracture constants (theory.md §6).
  bool damage_critical_stretch = false;
  bool has_microstructure = false;
  // [corrections] surface: the surface correction's plugin name (osb_cubic
  // refuses the energy method with cubic harmonics, theory.md §5.1).
  std::string surface_correction = "moment";
};

}  // namespace pdsim
