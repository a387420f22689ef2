#pragma once
// The run of one scene: owns the model and the outputs, and is the
// integrators' host (pdsim/interfaces/integrator.hpp): boundary conditions,
// stable step, outputs, progress, finiteness checks, interruption,
// checkpoints.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/model/subdomain.hpp"
#include "pdsim/run/output_writer.hpp"
#include "pdsim/run/run_summary.hpp"

namespace pdsim {

class Scene;
class Registry;
class Progress;
class CrackTracker;
class BoundaryConditions;

struct RunOptions {
  std::string out_dir;     // empty: [output] directory
  int threads = 0;         // 0: OpenMP default
  bool quiet = false;      // no progress line
  bool resume = false;     // continue from the newest checkpoint
  bool overwrite = false;  // remove an earlier run's outputs first (else such a directory is refused)
  bool write_outputs = true;
  // The lattice split over the ranks of this MPI job (pdsim run on several
  // ranks, docs/mpi.md "Subdomains"); a study's case runs on one rank.
  bool split_over_ranks = false;
  // A driver that runs the scene a few steps at a time (the Python module,
  // python/src/stepped_run.hpp) gets control on the run's own thread: once
  // set-up is done (step -1, before the integrator starts) and at the end
  // of every dynamic step, after that step's outputs.  It may block there
  // and read or change the model; returning false stops the run as an
  // interrupt does.
  std::function<bool(long step)> pause;
};

class Simulation final : public IntegratorHost {
 public:
  Simulation(const Scene& scene, const Registry& registry, RunOptions options);
  ~Simulation() override;

  // Runs the integrator, writes the outputs, returns the exit code.
  int run();

  const Scene& scene() const { return scene_; }
  RunSummary& summary() { return summary_; }
  // Rows of energy.csv recorded so far (dynamics).
  const std::vector<EnergyRow>& energy_rows() const { return energy_rows_; }
  // The last step end_of_step() saw (dynamics; start_step() before the first).
  long current_step() const { return current_step_; }
  double start_time() const { return start_time_; }
  bool interrupted() const;
  // Asks the run to stop at its next step or iteration, as SIGINT does, but
  // for this run alone (any thread may call it).
  void request_stop() { stop_requested_ = true; }
  // Valid once set-up is done (from the pause hook at step -1 on).
  bool ready() const { return static_cast<bool>(model_); }
  // The time end_of_step() last saw (dynamics; 0 before the first step).
  double time() const { return summary_.time; }
  // A frame of the current state into the output directory, added to the
  // .pvd (OutputError when the run writes no outputs).
  void write_frame_now();
  // An external body force density (N/m^3) on every cell, added to the
  // tractions' from the next boundary-condition update on; x then y, each
  // sized grid cells.  Available before the integrator starts, or at any
  // time in a scene with tractions (whose body force the integrator reads
  // already).  Returns the array the caller may write.
  std::vector<double>& user_body_force();
  // The prescribed velocity of a velocity boundary, from the next step on;
  // its displacement stays continuous (InputError for an unknown name or a
  // boundary of another type).
  void set_boundary_velocity(const std::string& name, double vx, double vy);

  // --- IntegratorHost
  Model& model() override { return *model_; }
  const Params& solver() const override { return solver_; }
  bool damage_enabled() const override { return static_cast<bool>(model_->damage); }
  void apply_boundary_conditions(double t) override;
  StableStep stable_step() override;
  void begin_dynamics(long steps, double dt, const StableStep& stable) override;
  bool end_of_step(long step, double t) override;
  bool iteration(long it, double residual, double tolerance) override;
  void end_statics(long iterations, bool converged, double residual) override;
  long start_step() const override { return start_step_; }
  void check_finite(long step, double t) const override;

 private:
  void setup();
  // A run split over ranks (simulation_ranks.cpp, docs/mpi.md "Subdomains").
  // Runs fn on rank 0 alone, then every rank learns whether it failed.
  void on_root(const std::function<void()>& fn);
  // Runs fn on every rank; an input error on any of them is reported once,
  // by rank 0 (the lowest failing rank's message), and ends every rank.
  void on_every_rank(const std::function<void()>& fn) const;
  bool root() const { return !links_ || links_->rank == 0; }
  // Whether any rank was asked to stop (each rank then stops at this step).
  bool any_rank_stopping();
  // check_finite, and on several ranks the lowest failing rank's message
  // (its first point is the first of the whole lattice), the others ending
  // with its exit code.
  void check_finite_on_every_rank(long step, double t) const;
  void sum_counts_over_ranks();
  void fill_split_summary();
  void record_energy(double t);
  // Checkpoints (checkpoint.cpp; on several ranks checkpoint_ranks.cpp).
  void write_checkpoint(long step, double t);
  std::string checkpoint_bytes(long step, double t) const;
  bool load_checkpoint();
  bool adopt_checkpoint(const std::filesystem::path& path);
  void write_checkpoint_piece(long step, const std::string& bytes);
  bool load_checkpoint_pieces();
  // One process: an input error when the directory holds a split run's
  // checkpoints.
  void refuse_checkpoints_of_ranks(const std::filesystem::path& dir) const;
  void finish_summary();
  // The end of a dynamic run: energy.csv, the crack's tables and damage.png.
  void write_dynamic_outputs();
  void run_integrator();
  std::string plugin_names() const;
  bool allow_unconverged() const;  // solver.allow_unconverged

  const Scene& scene_;
  const Registry& registry_;
  RunOptions options_;
  Params solver_;
  std::shared_ptr<const RankLinks> links_;  // null on one process
  long long point_offset_ = 0;              // owned points on the ranks before this one
  // A numerical failure every rank agreed on, and on rank 0 the failing
  // rank's message, for the summary: set by check_finite_on_every_rank,
  // const as IntegratorHost::check_finite is.
  mutable bool agreed_failure_ = false;
  mutable std::string agreed_failure_message_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<BoundaryConditions> boundaries_;
  std::shared_ptr<Integrator> integrator_;
  std::unique_ptr<OutputWriter> output_;
  std::unique_ptr<Progress> progress_;
  std::unique_ptr<CrackTracker> crack_;
  RunSummary summary_;
  std::vector<EnergyRow> energy_rows_;

  long steps_ = 0;
  double dt_ = 0.0;
  long frame_every_ = 0, energy_every_ = 0, checkpoint_every_ = 0;
  long start_step_ = 0;
  long current_step_ = 0;
  bool stepped_ = false;      // end_of_step() has run
  bool integrating_ = false;  // the integrator has started
  std::atomic<bool> stop_requested_{false};
  double start_time_ = 0.0;
  // Wall time of the runs before a resume (from the checkpoint): a resumed
  // run's wall_seconds covers the whole computation, not only its own part.
  double earlier_wall_seconds_ = 0.0;
  std::chrono::steady_clock::time_point run_start_{};
};

}  // namespace pdsim
