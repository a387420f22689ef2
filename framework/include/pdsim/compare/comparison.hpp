#pragma once
// A PD run against its reference solution: the numbers of compare.json and
// the files pdsim compare writes next to the run's own outputs.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "pdsim/compare/field_error.hpp"

namespace pdsim {

struct ComparisonReport {
  std::string scene, scene_file, material;
  std::string pd_solver;      // [solver] type
  bool pd_nonlinear = false;  // the PD state includes geometric nonlinearity (adr), the reference does not
  std::string reference;      // [reference] type
  std::size_t points = 0, bonds = 0;
  long iterations = -1;  // PD static solver
  bool converged = false;
  double residual = -1.0;
  std::size_t dofs = 0;  // reference unknowns
  double pd_wall_seconds = 0.0, reference_wall_seconds = 0.0;
  FieldError field;  // all material points, against the material as the scene states it
  // Against the model's own continuum (Material::stiffness): what the
  // lattice and the horizon cost.  `field` is the model error: the model's
  // continuum (bb_isotropic's fixed nu, an average of a crystal) included.
  FieldError discretisation;
  bool physical_reference = false;  // `field` is against a physical material that differs from the model's continuum
  std::vector<ProbeError> probes;
  std::vector<std::pair<std::string, double>> reference_figures;
};

// The field and probe errors of the model's displacement (fills `field` and
// `probes` of a report).
void compare_solutions(const Model& m, const ReferenceSolution& ref, const std::vector<ProbeLine>& probes,
                       ComparisonReport& report);
// Why a nonlinear PD state differs from a linear reference (compare.json,
// report, warning).
std::string nonlinearity_note(const std::string& solver);
// compare.json text.
std::string comparison_json(const ComparisonReport& r);
// The reference's nodes as a one-frame series: <dir>/<stem>.pvd and
// <dir>/<stem>_000000.vtu (atomically).  Throws OutputError.
void write_reference_frames(const std::filesystem::path& dir, const std::string& stem, const ReferenceSolution& ref);
// error.png: |u_pd - u_ref| / max |u_ref| over the PD points.
void write_error_picture(const std::filesystem::path& path, const Model& m, const ReferenceSolution& ref,
                         const std::string& title);

}  // namespace pdsim
