#include "pdsim/compare/comparison.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "pdsim/model/model.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/output/field_picture.hpp"
#include "pdsim/output/vtk_io.hpp"

namespace pdsim {

void compare_solutions(const Model& m, const ReferenceSolution& ref, const std::vector<ProbeLine>& probes,
                       ComparisonReport& report) {
  report.field = field_error(m, ref);
  report.probes.clear();
  for (const auto& line : probes) report.probes.push_back(probe_error(m, ref, line));
}

namespace {

// NaN and infinity have no JSON form: null.
nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

}  // namespace

std::string nonlinearity_note(const std::string& solver) {
  return "the PD solution of '" + solver +
         "' includes geometric nonlinearity and the reference is linear elastic: they differ at first order in "
         "the strain besides the discretisation error; `pdsim compare --linear` compares the linearised PD "
         "solution (cg_static)";
}

std::string comparison_json(const ComparisonReport& r) {
  nlohmann::ordered_json j;
  j["scene"] = r.scene;
  j["scene_file"] = r.scene_file;
  j["material"] = r.material;
  j["pd_solver"] = r.pd_solver;
  j["pd_geometric_nonlinearity"] = r.pd_nonlinear;
  if (r.pd_nonlinear) j["note"] = nonlinearity_note(r.pd_solver);
  j["reference"] = r.reference;
  j["points"] = r.points;
  j["bonds"] = r.bonds;
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["residual"] = number(r.residual);
  j["dofs"] = r.dofs;
  j["field_rel_l2"] = number(r.field.rel_l2);
  j["max_abs_error"] = number(r.field.max_abs);
  j["reference_max_displacement"] = number(r.field.reference_max);
  j["pd_max_displacement"] = number(r.field.value_max);
  j["compared_points"] = r.field.points;
  // theory.md §15: the model error is PD against the material as the scene
  // states it; the discretisation error is PD against the model's own
  // continuum.  They are one number when the two continua agree.
  nlohmann::ordered_json model;
  model["rel_l2"] = number(r.field.rel_l2);
  model["max_abs_error"] = number(r.field.max_abs);
  model["against"] = "the material as the scene states it";
  j["model_error"] = std::move(model);
  nlohmann::ordered_json disc;
  disc["rel_l2"] = number(r.discretisation.rel_l2);
  disc["max_abs_error"] = number(r.discretisation.max_abs);
  disc["against"] = "the model's own continuum (its stiffness())";
  j["discretisation_error"] = std::move(disc);
  j["model_continuum_differs"] = r.physical_reference;
  j["pd_wall_seconds"] = r.pd_wall_seconds;
  j["reference_wall_seconds"] = r.reference_wall_seconds;
  nlohmann::ordered_json probes = nlohmann::ordered_json::object();
  for (const auto& p : r.probes) {
    nlohmann::ordered_json e;
    e["ux_rel_l2"] = number(p.ux_rel_l2);
    e["uy_rel_l2"] = number(p.uy_rel_l2);
    e["samples"] = p.samples;
    e["skipped"] = p.skipped;
    probes[p.name] = std::move(e);
  }
  j["probes"] = std::move(probes);
  nlohmann::ordered_json figures = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.reference_figures) figures[k] = number(v);
  j["reference_figures"] = std::move(figures);
  return j.dump(2) + "\n";
}

void write_reference_frames(const std::filesystem::path& dir, const std::string& stem, const ReferenceSolution& ref) {
  ensure_directory(dir);
  std::string file = stem;
  file.append("_000000.vtu");
  write_vtu(dir / file, ref.nodes);
  std::string pvd = stem;
  pvd.append(".pvd");
  PvdSeries series(dir / pvd);
  series.add(0.0, file);
  series.write();
}

void write_error_picture(const std::filesystem::path& path, const Model& m, const ReferenceSolution& ref,
                         const std::string& title) {
  const std::vector<double> err = relative_error_field(m, ref);
  std::vector<std::ptrdiff_t> cells;
  double vmax = 0.0;
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    cells.push_back(c);
    if (std::isfinite(err[c])) vmax = std::max(vmax, err[c]);
  }
  FieldPicture pic;
  pic.title = title;
  pic.label = "error / max |u_ref|";
  pic.vmin = 0.0;
  pic.vmax = vmax > 0.0 ? vmax : 1.0;
  write_field_png(path, m.grid, err, cells, pic);
}

}  // namespace pdsim
