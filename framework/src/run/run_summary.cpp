#include "pdsim/run/run_summary.hpp"

#include <nlohmann/json.hpp>

namespace pdsim {

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scene"] = s.scene;
  j["scene_file"] = s.scene_file;
  j["status"] = s.status;
  j["solver"] = s.solver;
  j["material"] = s.material;
  if (!s.surface_correction.empty()) {
    nlohmann::ordered_json c;
    c["surface"] = s.surface_correction;
    if (s.correction_fallback_points >= 0) c["fallback_points"] = s.correction_fallback_points;
    j["corrections"] = c;
  }
  j["points"] = s.points;
  j["fictitious_points"] = s.fictitious_points;
  j["bonds"] = s.bonds;
  j["threads"] = s.threads;
  j["ranks"] = s.ranks;
  if (s.ranks > 1)
    j["subdomains"] = {{"ghost_fraction", s.ghost_fraction}, {"halo_bytes_per_step", s.halo_bytes_per_step}};
  j["wall_seconds"] = s.wall_seconds;
  j["setup_seconds"] = s.setup_seconds;
  j["force_seconds"] = s.force_seconds;
  j["force_evaluations"] = s.force_evaluations;
  j["bond_visits_per_second"] = s.bond_visits_per_second;
  j["linear_evaluations"] = s.linear_evaluations;
  j["linear_seconds"] = s.linear_seconds;
  if (s.iterations >= 0) {
    j["iterations"] = s.iterations;
    j["converged"] = s.converged;
    j["residual"] = s.residual;
  }
  if (s.steps >= 0) {
    j["steps"] = s.steps;
    if (s.steps_completed >= 0) j["steps_completed"] = s.steps_completed;
    j["dt"] = s.dt;
    j["dt_stable"] = s.dt_stable;
    j["dt_stable_gershgorin"] = s.dt_stable_gershgorin;
    j["time"] = s.time;
  }
  j["max_damage"] = s.max_damage;
  if (s.has_crack) {
    nlohmann::ordered_json c;
    c["initiated"] = s.crack.initiated;
    c["initiation_time"] =
        s.crack.initiated ? nlohmann::ordered_json(s.crack.initiation_time) : nlohmann::ordered_json();
    c["length"] = s.crack.length;
    c["average_speed"] = s.crack.average_speed;
    c["speed_before_link_up"] = s.crack.speed_before_link_up;
    c["intergranular_fraction"] = s.crack.intergranular_fraction;
    c["broken_bonds"] = s.crack.broken_bonds;
    c["tip"] = {s.crack.tip_x, s.crack.tip_y};
    auto or_null = [](double v) { return v >= 0.0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
    c["link_up_time"] = or_null(s.crack.link_up_time);
    c["separate_pieces"] = s.crack.separate_pieces;
    c["path_deviation"] = s.crack.path_deviation;
    c["boundary_misorientation_zone"] = or_null(s.crack.boundary_misorientation_zone);
    c["boundary_misorientation_cracked"] = or_null(s.crack.boundary_misorientation_cracked);
    j["crack"] = c;
  }
  j["memory"] = {{"point_field_bytes", s.point_field_bytes},
                 {"bond_data_bytes", s.bond_data_bytes},
                 {"bond_state_bytes", s.bond_state_bytes}};
  for (const auto& [k, v] : s.figures) j[k] = v;
  j["warnings"] = s.warnings;
  if (!s.error.empty()) j["error"] = s.error;
  return j.dump(2) + "\n";
}

}  // namespace pdsim
