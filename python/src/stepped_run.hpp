#pragma once
// One scene's run, driven a few steps at a time.  The integrators are
// plugins that own their loop (pdsim/interfaces/integrator.hpp), so the run
// goes on a thread of its own, the same Simulation::run() as `pdsim run`,
// and waits in the pause hook of the host (RunOptions::pause) at the end of
// a step until the caller asks for more.  The numbers are therefore the
// command's, bit for bit: nothing in the loop changes, only where it waits.
//
// The model may be read and changed while the run waits (after the
// constructor, advance() and finish() return), never while it runs.
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "pdsim/run/simulation.hpp"

namespace pdsim {

class Scene;
class Registry;

class SteppedRun {
 public:
  // Polled while the caller waits (every few tens of milliseconds); true
  // means the caller was interrupted (Ctrl-C in Python).
  using InterruptCheck = std::function<bool()>;

  // Starts the run and waits until its set-up is done (the model is built,
  // nothing integrated).  Rethrows what the set-up threw.  Interrupted: the
  // run is stopped, and interrupted() is true.
  SteppedRun(std::shared_ptr<const Scene> scene, const Registry& registry, RunOptions options,
             const InterruptCheck& check);
  // Stops the run at its next step (as an interrupt does) and waits for it.
  ~SteppedRun();
  SteppedRun(const SteppedRun&) = delete;
  SteppedRun& operator=(const SteppedRun&) = delete;

  // Dynamics: runs n more steps (fewer at the scene's end; at its end the
  // run finishes, as finish() does).  Returns false when interrupted: the
  // run then waits at the end of the step it was in.
  bool advance(long n, const InterruptCheck& check);
  // To the scene's end (its steps, or a static solver's convergence).
  // Returns false when interrupted: dynamics wait at the end of the step
  // they were in; a static solver stops (the run ends "interrupted").
  bool finish(const InterruptCheck& check);

  Simulation& simulation() { return sim_; }
  // The constructor was interrupted: the run was stopped before it began.
  bool setup_interrupted() const { return setup_interrupted_; }
  bool done() const;
  // The steps completed (0 before the first; -1 when the scene is static).
  long step() const;
  int exit_code() const;

 private:
  bool on_pause(long step);  // on the run's thread
  void work();
  // Waits until the run pauses at target_ or ends; on an interrupt, stops
  // it as `interrupt` says and waits again.  Then rethrows the run's error.
  bool wait(const InterruptCheck& check, bool stop_on_interrupt);

  std::shared_ptr<const Scene> scene_;  // Simulation keeps a reference
  Simulation sim_;
  bool dynamic_ = false;
  bool setup_interrupted_ = false;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  long target_ = -1;   // the run pauses at the first step >= target_
  long reached_ = -2;  // the last pause point passed (-1: set-up)
  bool paused_ = false;
  bool stop_ = false;
  bool done_ = false;
  int exit_code_ = 0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace pdsim
