// `pdsim compare SCENE`: the PD scene with its static solver, then the
// reference solver of its [reference] table (default: fem) on the same
// model, and the difference (compare.json, error.png, fem/ frames) next to
// the run's usual outputs.  The comparison itself is run_comparison()
// (compare/compare_run.hpp), which pdsim study runs too.
#include <iostream>

#include "commands.hpp"
#include "pdsim/compare/compare_run.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim::cli {

int command_compare(const Registry& registry, const Options& o) {
  install_interrupt_handlers();
  if (o.args.size() != 1) throw InputError("pdsim compare: expected one scene file (see pdsim --help)");
  std::vector<std::string> overrides = o.overrides;
  if (o.linear) overrides.push_back("solver.type=cg_static");
  const Scene scene = load_compare_scene(o.args.front(), overrides, registry);
  for (const auto& w : scene.warnings()) std::cerr << "pdsim: warning: " << w << "\n";

  RunOptions ro;
  ro.out_dir = o.out;
  ro.threads = o.threads;
  ro.quiet = o.quiet;
  ro.overwrite = o.overwrite;
  ro.split_over_ranks = ranks::count() > 1;
  const CompareOutcome c = run_comparison(scene, registry, ro);
  for (const auto& w : c.warnings) std::cerr << "pdsim: warning: " << w << "\n";
  if (c.exit_code == kExitNotConverged) {
    std::cerr << "pdsim: not_converged: the PD solution is not compared (solver.allow_unconverged = true compares "
                 "it anyway); outputs in "
              << c.dir.string() << "\n";
  }
  if (!c.compared) return c.exit_code;  // interrupted or not converged: nothing to compare

  const ComparisonReport& report = c.report;
  std::cerr << "pdsim: compare: displacement error " << format_sig(100.0 * report.field.rel_l2, 3)
            << " % (relative L2 over " << report.field.points << " points), max " << format_sig(report.field.max_abs, 3)
            << " m of " << format_sig(report.field.reference_max, 3) << " m; PD "
            << format_sig(c.summary.wall_seconds, 3) << " s, " << report.reference << " "
            << format_sig(report.reference_wall_seconds, 3) << " s (" << report.dofs << " dofs); outputs in "
            << c.dir.string() << "\n";
  return kExitOk;
}

}  // namespace pdsim::cli
