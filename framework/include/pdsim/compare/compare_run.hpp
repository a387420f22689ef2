#pragma once
// The whole of `pdsim compare` as a function, so that the command and the
// studies (pdsim study, mode = "compare") run the same comparison: the PD
// scene with its static solver, then the scene's reference solver (default
// fem) on the same model, and compare.json, error.png and <reference>/
// frames next to the run's usual outputs.
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/compare/comparison.hpp"
#include "pdsim/run/run_summary.hpp"
#include "pdsim/run/simulation.hpp"

namespace pdsim {

class Registry;
class Scene;

// The reference solver a scene without a [reference] table is compared with.
inline constexpr const char* kDefaultReference = "fem";

// The scene, with `reference.type = fem` added when it has no [reference]
// table (so resolved.toml records the reference's defaults too).  Throws
// InputError.
Scene load_compare_scene(const std::string& path, const std::vector<std::string>& overrides, const Registry& registry);

struct CompareOutcome {
  int exit_code = 0;          // kExitOk, or the interrupt's exit code (then nothing was compared)
  bool compared = false;      // compare.json and the pictures are written
  RunSummary summary;         // of the PD run
  ComparisonReport report;    // when compared
  std::filesystem::path dir;  // output directory
  // Warnings that arose after the scene was loaded: the run's own, and one
  // for a PD solver that did not converge.
  std::vector<std::string> warnings;
};

// Refuses a dynamic solver (InputError at solver.type) before the PD run
// costs anything, runs it, then the reference solver.  Throws InputError,
// NumericalError (from either solver), PluginError (a reference plugin
// that failed otherwise) and OutputError.
CompareOutcome run_comparison(const Scene& scene, const Registry& registry, const RunOptions& options);

}  // namespace pdsim
