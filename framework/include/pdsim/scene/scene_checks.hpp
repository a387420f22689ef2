#pragma once
// Cross-key rules of the framework's sections (one of `side`/`region`, a
// rectangle with min < max, ...) and the plugins' own check hooks.
#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/plugin/scene_context.hpp"
#include "pdsim/scene/boundary_spec.hpp"

namespace pdsim {

class Registry;

SceneContext make_scene_context(const Params& root, const std::string& file);
// The cross-key checks of a validated scene; returns its typed boundaries
// and no-fail zones (meaningful only when `diag` holds no errors).
SceneSpecs check_scene(const Params& root, const SceneContext& ctx, const Registry& registry, Diagnostics& diag);

}  // namespace pdsim
