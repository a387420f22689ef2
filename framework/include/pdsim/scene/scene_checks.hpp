#pragma once
// Cross-key rules of the framework's sections (one of `side`/`region`, a
// rectangle with min < max, ...) and the plugins' own check hooks.
#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/plugin/scene_context.hpp"

namespace pdsim {

class Registry;

SceneContext make_scene_context(const Params& root, const std::string& file);
void check_scene(const Params& root, const SceneContext& ctx, const Registry& registry, Diagnostics& diag);

}  // namespace pdsim
