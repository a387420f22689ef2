#pragma once
// What summary.json reports (docs/scenes.md "Output directory").
#include <map>
#include <string>
#include <vector>

namespace pdsim {

struct CrackSummary {
  bool initiated = false;
  double initiation_time = -1.0;
  double length = 0.0;
  double average_speed = 0.0;         // theory.md §10: to the end or the boundary
  double speed_before_link_up = 0.0;  // the same, ended before cracks from two roots link
  double intergranular_fraction = 0.0;
  double tip_x = 0.0, tip_y = 0.0;
  std::size_t broken_bonds = 0;
  double link_up_time = -1.0;                     // cracks from two roots joined (-1: never)
  int separate_pieces = 0;                        // microcracks apart from the main crack, at the end
  double path_deviation = 0.0;                    // RMS of the centreline from the straight path through the roots
  double boundary_misorientation_zone = -1.0;     // mean over the process zone's boundaries (-1: none)
  double boundary_misorientation_cracked = -1.0;  // mean over those the crack runs along (-1: none)
};

struct RunSummary {
  std::string scene;
  std::string scene_file;
  std::string status = "running";  // "completed", "interrupted", "failed"
  std::string solver;
  std::string material;
  std::string surface_correction;             // corrections.surface
  long long correction_fallback_points = -1;  // moment correction only (theory.md §5.2)
  std::size_t points = 0;
  std::size_t fictitious_points = 0;
  std::size_t bonds = 0;
  int threads = 1;
  int ranks = 1;
  // A run split over ranks (docs/mpi.md "Subdomains"): ghost points held
  // per owned point, and the bytes all ranks send for the ghost rows per
  // step (statics: per iteration).
  double ghost_fraction = 0.0;
  double halo_bytes_per_step = 0.0;
  double wall_seconds = 0.0;
  double setup_seconds = 0.0;
  double force_seconds = 0.0;
  std::size_t force_evaluations = 0;   // of the force behind bond_visits_per_second
  std::size_t linear_evaluations = 0;  // of the linearised operator (CG, stable step)
  double linear_seconds = 0.0;
  double bond_visits_per_second = 0.0;
  // statics
  long iterations = -1;
  bool converged = false;
  double residual = -1.0;
  // dynamics
  long steps = -1;
  long steps_completed = -1;  // < steps when the run was interrupted or failed
  double dt = -1.0;
  double dt_stable = -1.0;
  double dt_stable_gershgorin = -1.0;
  double time = 0.0;
  double max_damage = 0.0;
  bool has_crack = false;
  CrackSummary crack;
  std::size_t point_field_bytes = 0;
  std::size_t bond_data_bytes = 0;
  std::size_t bond_state_bytes = 0;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> figures;  // model facts (grains, Type-2 bonds, ...)
  std::string error;
};

// JSON text of the summary.
std::string summary_json(const RunSummary& s);

}  // namespace pdsim
