#pragma once
// The scene checks that need the lattice's positions, made without building
// the model, so that `pdsim check` refuses what `pdsim run` would (issue 18,
// item 7): a body that holds no lattice point (lattice.spacing = 1 on a
// plate of 2 cm, or cut-outs that cover it), and boundary and no-fail
// regions that select no point.  Each scan stops at the first point found
// and is skipped when it would be longer than kMaxLatticeScan cells, so
// checking stays cheap; the model builder refuses the same cases in any
// event.
#include <cstddef>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/plugin/scene_context.hpp"
#include "pdsim/scene/boundary_spec.hpp"

namespace pdsim {

inline constexpr double kMaxLatticeScan = 4.0e6;

// Records the problems in `diag`; does nothing when it holds errors already
// (the body may then not be constructible).
void check_lattice_points(const Params& root, const SceneContext& ctx, const SceneSpecs& specs, Diagnostics& diag);

}  // namespace pdsim
