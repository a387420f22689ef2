#include "pdsim/compare/compare_run.hpp"

#include <new>

#include "pdsim/compare/physical_reference.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/interfaces/reference.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/gathered_lattice.hpp"
#include "pdsim/run/rank_links.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

Scene load_compare_scene(const std::string& path, const std::vector<std::string>& overrides, const Registry& registry) {
  // Every return is a fresh prvalue: a Scene must not be copied or moved,
  // since its context points into its own tables.
  if (load_scene(path, overrides, registry).has("reference")) return load_scene(path, overrides, registry);
  registry.require(PluginKind::Reference, kDefaultReference);
  std::vector<std::string> with_reference = overrides;
  std::string dflt = "reference.type=";
  dflt.append(kDefaultReference);
  with_reference.push_back(dflt);
  return load_scene(path, with_reference, registry);
}

namespace {

// The model of the whole lattice, as one process builds it, with the PD
// displacements of a split run gathered on this process (rank 0).
std::unique_ptr<Model> whole_model(const Scene& scene, const Registry& registry, const GatheredLattice& lattice,
                                   const std::vector<double>& ux, const std::vector<double>& uy, int ranks) {
  try {
    std::unique_ptr<Model> whole = Model::build(scene, registry, ModelNeeds{false});
    const Grid& from = lattice.grid();
    for (const auto c : whole->points) {
      const auto at = static_cast<std::size_t>(from.index(whole->grid.i_of(c), whole->grid.j_of(c)));
      whole->fields.ux[c] = ux[at];
      whole->fields.uy[c] = uy[at];
    }
    return whole;
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("pdsim compare on " + std::to_string(ranks) + " ranks: rank 0 builds the whole lattice (" +
                             std::to_string(lattice.points().size()) +
                             " points) and runs the reference solver alone, and ran out of memory; compare a coarser "
                             "lattice");
  }
}

}  // namespace

CompareOutcome run_comparison(const Scene& scene, const Registry& registry, const RunOptions& options) {
  CompareOutcome out;
  // Refuse what cannot be compared before the PD run costs anything.
  const Params solver = scene.section("solver");
  const auto integrator =
      registry.create<Integrator>(PluginKind::Integrator, solver.string("type"), {solver, scene.context()});
  if (!integrator->is_static()) {
    solver.fail("type", "pdsim compare compares static solutions, but solver '" + solver.string("type") +
                            "' integrates in time; choose a static solver (e.g. --set solver.type=adr)");
  }
  const Params reference = scene.section("reference");
  const auto ref_solver =
      registry.create<ReferenceSolver>(PluginKind::Reference, reference.string("type"), {reference, scene.context()});

  out.dir = options.out_dir.empty() ? std::filesystem::path(scene.section("output").string("directory"))
                                    : std::filesystem::path(options.out_dir);
  Simulation sim(scene, registry, options);
  out.exit_code = sim.run();
  const RunSummary& s = sim.summary();
  out.summary = s;
  for (std::size_t i = scene.warnings().size(); i < s.warnings.size(); ++i) out.warnings.push_back(s.warnings[i]);
  if (out.exit_code != kExitOk) return out;  // interrupted or not converged: nothing to compare
  if (!s.converged) {
    out.warnings.push_back("the PD solver did not converge (residual " + format_sig(s.residual, 3) +
                           "); the comparison shows the unconverged state");
  }

  // On several ranks (docs/mpi.md "Compare over ranks") the reference runs
  // on rank 0 alone, on a model of the whole lattice holding the PD
  // displacements gathered from the ranks; the others wait for its outcome.
  Model& pd = sim.model();
  const bool split = pd.subdomain.split();
  const GatheredLattice lattice(pd);  // collective
  const std::vector<double> ux = split ? lattice.per_cell(pd.fields.ux) : std::vector<double>{};
  const std::vector<double> uy = split ? lattice.per_cell(pd.fields.uy) : std::vector<double>{};
  run_on_root(split ? pd.links.get() : nullptr, [&] {
    const std::unique_ptr<Model> whole =
        split ? whole_model(scene, registry, lattice, ux, uy, pd.links->count) : std::unique_ptr<Model>{};
    Model& model = whole ? *whole : pd;
    auto solve = [&] {
      try {
        return ref_solver->solve(model);
      } catch (const InputError& e) {
        // Copied here: the exception object's code lives in the plugin library,
        // which may be unloaded before the caller catches it (docs/writing-a-plugin.md).
        throw InputError(e.messages());
      } catch (const NumericalError& e) {
        throw NumericalError(e.what());
      } catch (const std::exception& e) {
        std::string msg = "reference plugin '";
        msg.append(reference.string("type")).append("' failed: ").append(e.what());
        throw PluginError(msg);
      }
    };
    // The reference solves the material as the scene states it; when the
    // model's own continuum differs (bb_isotropic's fixed nu, an isotropic
    // model's average of a crystal), a second solve measures the
    // discretisation error alone.
    const std::vector<Stiffness> physical = physical_stiffness_per_grain(scene.section("material"), model);
    const bool differs = !physical.empty() && !same_continuum(model, physical);
    model.reference_stiffness = differs ? physical : std::vector<Stiffness>{};
    const ReferenceSolution ref = solve();
    FieldError discretisation;
    double own_seconds = 0.0;
    if (differs) {
      model.reference_stiffness.clear();
      const ReferenceSolution own = solve();
      discretisation = field_error(model, own);
      own_seconds = own.wall_seconds;
    }

    ComparisonReport& report = out.report;
    report.scene = s.scene;
    report.scene_file = s.scene_file;
    report.material = s.material;
    report.pd_solver = s.solver;
    report.pd_nonlinear = !integrator->is_linear();
    if (report.pd_nonlinear) out.warnings.push_back(nonlinearity_note(s.solver));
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
    report.physical_reference = differs;
    report.discretisation = differs ? discretisation : report.field;
    report.reference_wall_seconds += own_seconds;
    if (differs) {
      out.warnings.push_back(
          "the model's own continuum differs from the material as the scene states it: model error " +
          format_sig(100.0 * report.field.rel_l2, 3) + " % (against the material), discretisation error " +
          format_sig(100.0 * report.discretisation.rel_l2, 3) + " % (against the model's continuum)");
    }

    out.compared = true;
    // Without outputs (a Python caller that wants the report only) nothing
    // is written: the report is in `out`.
    if (!options.write_outputs) return;
    std::string stem = std::filesystem::path(scene.file()).stem().string();
    if (stem.empty()) stem = "scene";
    write_reference_frames(out.dir / report.reference, stem, ref);
    const Params output = scene.section("output");
    // A split run's frames are .pvtu pieces, one per rank: the reference's
    // fields stay in its own frames there (docs/mpi.md).
    if (output.boolean("frames") && !split) {
      add_reference_to_frame(out.dir / (stem + "_000000.vtu"), model, output.boolean("include_fictitious"), ref);
    }
    std::string title = s.scene;
    title.append(": |u_pd - u_").append(report.reference).append("| / max |u_").append(report.reference);
    title.append("|, relative L2 ").append(format_sig(100.0 * report.field.rel_l2, 3)).append(" %");
    write_error_picture(out.dir / "error.png", model, ref, title);
    write_file_atomic(out.dir / "compare.json", comparison_json(report));
  });
  return out;
}

}  // namespace pdsim
