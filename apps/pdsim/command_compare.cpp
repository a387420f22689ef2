// `pdsim compare SCENE`: the PD scene with its static solver, then the
// reference solver of its [reference] table (default: fem) on the same
// model, and the difference (compare.json, error.png, fem/ frames) next to
// the run's usual outputs.
#include <iostream>

#include "commands.hpp"
#include "pdsim/compare/comparison.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/interfaces/reference.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim::cli {

namespace {

constexpr const char* kDefaultReference = "fem";

// The scene, with [reference] type = fem added when it has no [reference]
// table (so resolved.toml records the reference's defaults too).
Scene load_compare_scene(const Registry& registry, const Options& o) {
  if (o.args.size() != 1) throw InputError("pdsim compare: expected one scene file (see pdsim --help)");
  Scene scene = load_scene(o.args.front(), o.overrides, registry);
  if (scene.has("reference")) return scene;
  registry.require(PluginKind::Reference, kDefaultReference);
  std::vector<std::string> overrides = o.overrides;
  std::string dflt = "reference.type=";
  dflt.append(kDefaultReference);
  overrides.push_back(dflt);
  return load_scene(o.args.front(), overrides, registry);
}

}  // namespace

int command_compare(const Registry& registry, const Options& o) {
  install_interrupt_handlers();
  const Scene scene = load_compare_scene(registry, o);
  for (const auto& w : scene.warnings()) std::cerr << "pdsim: warning: " << w << "\n";

  // Refuse what cannot be compared before the PD run costs anything.
  const Params solver = scene.section("solver");
  const auto integrator =
      registry.create<Integrator>(PluginKind::Integrator, solver.string("type"), {solver, scene.context()});
  if (!integrator->is_static()) {
    solver.fail("type", "pdsim compare compares static solutions, but solver '" + solver.string("type") +
                            "' integrates in time; choose a static solver (e.g. --set solver.type=adr)");
  }
  const Params reference = scene.section("reference");
  const auto ref_solver = registry.create<ReferenceSolver>(PluginKind::Reference, reference.string("type"),
                                                           {reference, scene.context()});

  RunOptions ro;
  ro.out_dir = o.out;
  ro.threads = o.threads;
  ro.quiet = o.quiet;
  Simulation sim(scene, registry, ro);
  const int code = sim.run();
  const RunSummary& s = sim.summary();
  for (std::size_t i = scene.warnings().size(); i < s.warnings.size(); ++i) {
    std::cerr << "pdsim: warning: " << s.warnings[i] << "\n";
  }
  if (code != kExitOk) return code;  // interrupted: nothing to compare
  if (!s.converged) {
    std::cerr << "pdsim: warning: the PD solver did not converge (residual " << format_sig(s.residual, 3)
              << "); the comparison shows the unconverged state\n";
  }

  const Model& model = sim.model();
  ReferenceSolution ref;
  try {
    ref = ref_solver->solve(model);
  } catch (const InputError& e) {
    // Copied here: the exception object's code lives in the plugin library,
    // which is unloaded before main() would catch it (ARCHITECTURE.md).
    throw InputError(e.messages());
  } catch (const NumericalError& e) {
    throw NumericalError(e.what());
  } catch (const std::exception& e) {
    std::string msg = "reference plugin '";
    msg.append(reference.string("type")).append("' failed: ").append(e.what());
    throw PluginError(msg);
  }

  ComparisonReport report;
  report.scene = s.scene;
  report.scene_file = s.scene_file;
  report.material = s.material;
  report.pd_solver = s.solver;
  report.reference = reference.string("type");
  report.points = s.points;
  report.bonds = s.bonds;
  report.iterations = s.iterations;
  report.converged = s.converged;
  report.residual = s.residual;
  report.dofs = ref.dofs;
  report.pd_wall_seconds = s.wall_seconds;
  report.reference_wall_seconds = ref.wall_seconds;
  report.reference_figures = ref.figures;
  compare_solutions(model, ref, probe_lines(scene.section("output")), report);

  const std::filesystem::path dir = o.out.empty() ? std::filesystem::path(scene.section("output").string("directory"))
                                                  : std::filesystem::path(o.out);
  std::string stem = std::filesystem::path(scene.file()).stem().string();
  if (stem.empty()) stem = "scene";
  write_reference_frames(dir / report.reference, stem, ref);
  std::string title = s.scene;
  title.append(": |u_pd - u_").append(report.reference).append("| / max |u_").append(report.reference);
  title.append("|, relative L2 ").append(format_sig(100.0 * report.field.rel_l2, 3)).append(" %");
  write_error_picture(dir / "error.png", model, ref, title);
  write_file_atomic(dir / "compare.json", comparison_json(report));

  std::cerr << "pdsim: compare: displacement error " << format_sig(100.0 * report.field.rel_l2, 3)
            << " % (relative L2 over " << report.field.points << " points), max " << format_sig(report.field.max_abs, 3)
            << " m of " << format_sig(report.field.reference_max, 3) << " m; PD " << format_sig(s.wall_seconds, 3)
            << " s, " << report.reference << " " << format_sig(ref.wall_seconds, 3) << " s (" << ref.dofs
            << " dofs); outputs in " << dir.string() << "\n";
  return kExitOk;
}

}  // namespace pdsim::cli
