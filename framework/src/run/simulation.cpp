#include "pdsim/run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>

#include <omp.h>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/output/run_directory.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/boundary_conditions.hpp"
#include "pdsim/run/crack_tracker.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/run/output_writer.hpp"
#include "pdsim/run/progress.hpp"
#include "pdsim/run/rank_links.hpp"
#include "pdsim/run/stable_step.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// An exception from inside a plugin during the run, with the step and the
// plugins named (exit 1: "anything else").
class PluginFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace

Simulation::Simulation(const Scene& scene, const Registry& registry, RunOptions options)
    : scene_(scene), registry_(registry), options_(std::move(options)) {}

Simulation::~Simulation() = default;

void Simulation::setup() {
  const SceneContext& ctx = scene_.context();
  solver_ = scene_.section("solver");
  integrator_ = registry_.create<Integrator>(PluginKind::Integrator, solver_.string("type"), {solver_, ctx});
  if (ctx.damage_enabled && !integrator_->supports_damage()) {
    solver_.fail("type", "solver '" + solver_.string("type") +
                             "' solves the linear elastic problem and cannot run a scene with [damage]; remove "
                             "[damage] or choose an explicit dynamics solver such as velocity_verlet");
  }
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  if (options_.split_over_ranks) links_ = job_rank_links();
  const Params output = scene_.section("output");
  std::filesystem::path dir = options_.out_dir.empty() ? std::filesystem::path(output.string("directory"))
                                                       : std::filesystem::path(options_.out_dir);
  // Before the model is built: refusing a used directory costs nothing.
  if (options_.write_outputs) {
    on_root([&] {
      prepare_run_directory(dir, options_.resume      ? RunDirectoryMode::Resume
                                 : options_.overwrite ? RunDirectoryMode::Overwrite
                                                      : RunDirectoryMode::Fresh);
    });
  }
  model_ = Model::build(scene_, registry_, ModelNeeds{!integrator_->is_static()}, links_);
  boundaries_ = std::make_unique<BoundaryConditions>(*model_);

  std::string stem = std::filesystem::path(scene_.file()).stem().string();
  if (stem.empty()) stem = "scene";
  output_ = std::make_unique<OutputWriter>(dir, stem, output);
  if (options_.write_outputs) {
    on_root([&] {
      ensure_directory(dir);
      // Whatever a killed run was writing when it died is removed, by the
      // next run in that directory, resumed or not.
      remove_stale_partials(dir);
      write_file_atomic(dir / "resolved.toml", scene_.resolved_text());
    });
  }
  if (model_->damage)
    crack_ = std::make_unique<CrackTracker>(*model_, scene_.section("damage").real("cracked_threshold"));

  summary_.scene = scene_.section("scene").string("name");
  summary_.scene_file = scene_.file();
  summary_.solver = solver_.string("type");
  summary_.material = scene_.section("material").string("type");
  summary_.threads = omp_get_max_threads();
  summary_.points = model_->material_points();
  summary_.fictitious_points = model_->grid.count(PointKind::Fictitious);
  summary_.bonds = model_->bonds.bond_count;
  summary_.has_crack = static_cast<bool>(model_->damage);
  sum_counts_over_ranks();
}

// The plugins this run uses, with their libraries, for a message about a
// failure inside one of them.
std::string Simulation::plugin_names() const {
  struct Use {
    const char* section;
    const char* key;
    PluginKind kind;
  };
  const Use uses[] = {{"solver", "type", PluginKind::Integrator},
                      {"material", "type", PluginKind::Material},
                      {"damage", "type", PluginKind::Damage},
                      {"microstructure", "type", PluginKind::Microstructure},
                      {"corrections", "surface", PluginKind::SurfaceCorrection},
                      {"corrections", "volume", PluginKind::VolumeCorrection}};
  std::string out;
  for (const auto& u : uses) {
    if (!scene_.has(u.section)) continue;
    const std::string name = scene_.section(u.section).string(u.key);
    const RegisteredPlugin* p = registry_.find(u.kind, name);
    if (!out.empty()) out.append("; ");
    out.append(kind_name(u.kind)).append(" '").append(name).append("'");
    if (p) out.append(" from ").append(registry_.describe_library(*p));
  }
  return out;
}

// The integrator's run.  Input, numerical and output errors keep their
// meaning (exit 2, 3, 1); any other exception came out of a plugin (the
// integrator, or a material, damage law or correction it called, possibly
// from inside a threaded kernel, whose exceptions Model carries out): it is
// reported with the step and the plugins of the run.
void Simulation::run_integrator() {
  integrating_ = true;
  auto where = [&] {
    std::string w = "the run failed ";
    if (model_->dynamic()) {
      // The step after the last one completed (step 0: the initial force).
      const long failing = stepped_ ? current_step_ + 1 : (start_step_ > 0 ? start_step_ + 1 : 0);
      w.append("at step ").append(std::to_string(failing));
    } else {
      w.append("during the static solution");
    }
    w.append(" inside a plugin (").append(plugin_names()).append("): ");
    return w;
  };
  try {
    integrator_->run(*this);
  } catch (const InputError&) {
    throw;
  } catch (const NumericalError&) {
    throw;
  } catch (const OutputError&) {
    throw;
  } catch (const PeerFailure&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginFailure(where() + e.what());
  } catch (...) {
    throw PluginFailure(where() + "an exception of unknown type");
  }
}

int Simulation::run() {
  const auto t0 = run_start_ = std::chrono::steady_clock::now();
  setup();
  summary_.setup_seconds = seconds_since(t0);
  // A failed run still leaves a summary saying so (when it can be written).
  auto record_failure = [&](const std::string& what) {
    summary_.status = "failed";
    summary_.error = what;
    if (model_->dynamic()) summary_.steps_completed = current_step_;
    summary_.wall_seconds = earlier_wall_seconds_ + seconds_since(t0);
    if (progress_) progress_->finish();
    // On several ranks every rank gets here after a numerical failure they
    // agreed on, and rank 0 writes the summary; after any other failure only
    // the failing rank does, and ends the job.
    if (links_ && !agreed_failure_) return;
    finish_summary();
    if (!options_.write_outputs || !root()) return;
    try {
      write_file_atomic(output_->dir() / "summary.json", summary_json(summary_));
    } catch (const OutputError&) {
      // The original error matters more than the summary.
    }
  };
  // A driver stepping the run (RunOptions::pause) takes over here, with
  // the model built and nothing integrated yet.
  if (options_.pause && !options_.pause(-1)) stop_requested_ = true;
  try {
    if (!stop_requested_) run_integrator();
    // Whatever the integrator did, the state it leaves is finite.
    check_finite(model_->dynamic() ? current_step_ : std::max<long>(summary_.iterations, 0), summary_.time);
  } catch (const NumericalError& e) {
    record_failure(e.what());
    throw;
  } catch (const PluginFailure& e) {
    record_failure(e.what());
    throw;
  } catch (const PeerFailure&) {
    if (agreed_failure_) record_failure(agreed_failure_message_);  // rank 0: the failing rank's message
    throw;
  }
  // A stop asked of this run alone ends it as SIGINT would.
  const int sig = interrupt_signal() != 0 ? interrupt_signal() : stop_requested_ ? SIGINT : 0;
  // A static solution above its tolerance is no result, unless accepted.
  const bool unconverged = !model_->dynamic() && !summary_.converged && !sig && !allow_unconverged();
  summary_.status = sig ? "interrupted" : unconverged ? "not_converged" : "completed";
  if (progress_) progress_->finish();
  const long last_step = model_->dynamic() ? current_step_ : 0;
  if (model_->dynamic()) summary_.steps_completed = current_step_;
  if (options_.write_outputs) {
    // An interrupted run leaves a checkpoint of the step it finished.  It is
    // written before the final frame, so it lists only the regular frames:
    // the resumed run then writes the same .pvd as an uninterrupted one.
    if (sig && model_->dynamic() && last_step > start_step_) write_checkpoint(last_step, summary_.time);
    output_->write_frame(*model_, last_step, summary_.time);
    output_->write_probes(*model_);
    if (model_->dynamic()) write_dynamic_outputs();
  }
  summary_.wall_seconds = earlier_wall_seconds_ + seconds_since(t0);
  finish_summary();
  if (options_.write_outputs && root()) write_file_atomic(output_->dir() / "summary.json", summary_json(summary_));
  if (sig == SIGINT) return kExitSigint;
  if (sig == SIGTERM) return kExitSigterm;
  return unconverged ? kExitNotConverged : kExitOk;
}

// energy.csv, crack.csv, crack_path.csv and damage.png, by rank 0; the
// picture from the pixel rows every rank samples of its own rows
// (field_picture_ranks.hpp).
void Simulation::write_dynamic_outputs() {
  const Centreline line = crack_ ? crack_->centreline(*model_) : Centreline{};
  if (root()) {
    output_->write_energy(*model_, energy_rows_);
    if (crack_) {
      output_->write_crack(crack_->rows());
      output_->write_crack_path(line);
    }
  }
  if (output_->draws_damage(*model_)) {
    output_->write_damage_picture(*model_, summary_.scene + "  t = " + format_sig(summary_.time, 4) + " s");
  }
}

bool Simulation::allow_unconverged() const {
  return solver_.has("allow_unconverged") && solver_.boolean("allow_unconverged");
}

void Simulation::finish_summary() {
  Model& m = *model_;
  // Bond visits per second of the nonlinear force (dynamics, ADR); a run
  // with linear evaluations only (cg_static) reports those.
  const bool nonlinear = m.force_evaluations() > 0 && m.force_seconds() > 0;
  summary_.force_evaluations = nonlinear ? m.force_evaluations() : m.linear_evaluations();
  summary_.force_seconds = nonlinear ? m.force_seconds() : m.linear_seconds();
  // The whole lattice's bonds (summed over the ranks of a split run) over
  // this rank's seconds in the force.
  summary_.bond_visits_per_second = summary_.force_seconds > 0 ? static_cast<double>(summary_.bonds) *
                                                                     summary_.force_evaluations / summary_.force_seconds
                                                               : 0.0;
  summary_.linear_evaluations = m.linear_evaluations();
  summary_.linear_seconds = m.linear_seconds();
  if (m.bonds.has_bond_state) {
    const auto phi = m.damage_index();
    double mx = 0.0;
    for (auto c : m.points) {
      if (m.grid.kind(c) == PointKind::Material) mx = std::max(mx, phi[c]);
    }
    summary_.max_damage = m.sums.max(mx);
  }
  if (crack_) crack_->fill(summary_.crack, m);
  summary_.point_field_bytes = m.point_bytes();
  summary_.bond_data_bytes = m.bonds.bond_data_bytes();
  summary_.bond_state_bytes = m.bonds.bond_state_bytes();
  summary_.warnings = scene_.warnings();
  for (const auto& w : m.warnings) summary_.warnings.push_back(w);
  summary_.figures = m.figures;
  summary_.surface_correction = m.correction_name;
  summary_.correction_fallback_points =
      m.bonds.weights.empty() ? -1 : static_cast<long long>(m.correction_fallback_points);
  fill_split_summary();
}

bool Simulation::interrupted() const {
  return interrupt_signal() != 0 || stop_requested_;
}

void Simulation::write_frame_now() {
  if (!options_.write_outputs) throw OutputError("this run writes no outputs (no output directory was given)");
  output_->write_frame(*model_, model_->dynamic() ? current_step_ : 0, summary_.time);
}

std::vector<double>& Simulation::user_body_force() {
  Fields& f = model_->fields;
  if (f.bx.empty()) {
    // The integrators read once, when they start, whether there is a body
    // force (velocity_verlet, cg_static, adr): later it would be ignored.
    if (integrating_) {
      throw InputError(
          "the body force of a scene without tractions must be set up before the first step or run (access it "
          "once before stepping)");
    }
    f.bx.assign(model_->grid.cells(), 0.0);
    f.by.assign(model_->grid.cells(), 0.0);
  }
  return boundaries_->user_body_force();
}

void Simulation::set_boundary_velocity(const std::string& name, double vx, double vy) {
  boundaries_->set_velocity(name, Vec2{vx, vy}, summary_.time);
}

void Simulation::apply_boundary_conditions(double t) {
  boundaries_->apply(t);
}

StableStep Simulation::stable_step() {
  return estimate_stable_step(*model_);
}

void Simulation::check_finite(long step, double t) const {
  const Model& m = *model_;
  const Fields& f = m.fields;
  struct Check {
    const char* name;
    const std::vector<double>* field;
  };
  const Check checks[] = {{"displacement x", &f.ux}, {"displacement y", &f.uy}, {"velocity x", &f.vx},
                          {"velocity y", &f.vy},     {"force x", &f.fx},        {"force y", &f.fy}};
  for (const auto& ch : checks) {
    if (ch.field->empty()) continue;
    const double* v = ch.field->data();
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      const auto c = m.points[p];
      if (std::isfinite(v[c])) continue;
      const Vec2 x = m.grid.position(c);
      std::string msg = "numerical failure at step " + std::to_string(step) + " (t = " + format_sig(t, 6) +
                        " s): " + ch.name + " is " +
                        (std::isnan(v[c]) ? "NaN"
                         : v[c] > 0       ? "+Inf"
                                          : "-Inf") +
                        " at point " + std::to_string(point_offset_ + static_cast<long long>(p)) +
                        " (x = " + format_sig(x.x, 6) + ", y = " + format_sig(x.y, 6) + ")";
      if (summary_.dt > 0 && summary_.dt_stable > 0 && summary_.dt > summary_.dt_stable) {
        msg += "; dt = " + format_sig(summary_.dt) + " s exceeds the stable step " + format_sig(summary_.dt_stable) +
               " s (solver.allow_unstable is set)";
      }
      throw NumericalError(msg);
    }
  }
}

void Simulation::begin_dynamics(long steps, double dt, const StableStep& stable) {
  steps_ = steps;
  dt_ = dt;
  summary_.steps = steps;
  summary_.dt = dt;
  summary_.dt_stable = stable.value();
  summary_.dt_stable_gershgorin = stable.gershgorin;
  const Params output = scene_.section("output");
  frame_every_ = output.integer("every");
  energy_every_ = output.integer("energy_every");
  if (energy_every_ == 0) energy_every_ = std::max<long>(1, steps / 200);
  checkpoint_every_ = output.integer("checkpoint_every");
  if (options_.resume && !load_checkpoint()) {
    std::cerr << "pdsim: no complete checkpoint in " << output_->dir().string() << "; starting from step 0\n";
  }
  current_step_ = start_step_;
  progress_ = std::make_unique<Progress>("steps", steps, !options_.quiet);
}

bool Simulation::end_of_step(long step, double t) {
  Model& m = *model_;
  summary_.time = t;
  check_finite_on_every_rank(step, t);
  current_step_ = step;
  stepped_ = true;
  boundaries_->accumulate_work(t);  // external work, trapezoidal in time

  const bool last = step >= steps_;
  if (crack_) crack_->watch(m, t);
  if (step % energy_every_ == 0 || last) record_energy(t);
  if (options_.write_outputs && output_->frames_enabled() && frame_every_ > 0 && step % frame_every_ == 0 && !last) {
    output_->write_frame(m, step, t);
  }
  if (options_.write_outputs && checkpoint_every_ > 0 && step > start_step_ && step % checkpoint_every_ == 0 && !last) {
    write_checkpoint(step, t);
  }
  if (progress_) progress_->update(step);
  // A stop asked at the last step changes nothing: the run is complete.
  if (options_.pause && !options_.pause(step) && !last) stop_requested_ = true;
  return !any_rank_stopping();
}

void Simulation::record_energy(double t) {
  Model& m = *model_;
  const Fields& f = m.fields;
  const double V = m.cell_volume();
  double kinetic = m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) {
    const unsigned char fixed = m.constrained[c];
    return (fixed & kConstrainX ? 0.0 : f.vx[c] * f.vx[c]) + (fixed & kConstrainY ? 0.0 : f.vy[c] * f.vy[c]);
  });
  kinetic *= 0.5 * m.density * V;
  EnergyRow row{t, kinetic, m.strain_energy(), 0.0, {}};
  for (const auto& b : m.boundaries) {
    row.boundary_work.push_back(b.work);
    row.external_work += b.work;
  }
  energy_rows_.push_back(std::move(row));
  if (crack_) crack_->observe(m, t);
}

bool Simulation::iteration(long it, double residual, double tolerance) {
  if (!progress_) {
    progress_ = std::make_unique<Progress>("iterations", solver_.integer("max_iterations"), !options_.quiet);
  }
  // The time left follows the residual's decay towards the tolerance, not
  // max_iterations; a solver that cannot see its residual passes NaN, and
  // the line then shows progress only.
  if (it % 10 == 0 || it <= 1) {
    progress_->update_converging(
        it, residual, tolerance,
        std::isnan(residual) ? std::string()
                             : "residual " + format_sig(residual, 3) + " (tolerance " + format_sig(tolerance, 2) + ")");
  }
  return !any_rank_stopping();
}

void Simulation::end_statics(long iterations, bool converged, double residual) {
  summary_.iterations = iterations;
  summary_.converged = converged;
  summary_.residual = residual;
  if (!converged && interrupted()) {
    model_->warnings.push_back("the static solver was interrupted after " + std::to_string(iterations) +
                               " iterations (relative residual " + format_sig(residual, 3) + ")");
  } else if (!converged) {
    model_->warnings.push_back("the static solver stopped after " + std::to_string(iterations) +
                               " iterations without reaching the tolerance (relative residual " +
                               format_sig(residual, 3) + "); raise solver.max_iterations" +
                               (allow_unconverged() ? std::string(" (accepted: solver.allow_unconverged = true)")
                                                    : std::string(", or set solver.allow_unconverged = true to "
                                                                  "accept it; exit 4")));
  }
}

}  // namespace pdsim
