#include "stepped_run.hpp"

#include <chrono>
#include <limits>

#include "pdsim/scene/scene.hpp"

namespace pdsim {

namespace {

// How often a waiting caller looks for Ctrl-C: short enough to feel
// immediate, long enough to cost nothing.
constexpr auto kPollInterval = std::chrono::milliseconds(20);

RunOptions with_pause(RunOptions options, std::function<bool(long)> pause) {
  options.pause = std::move(pause);
  return options;
}

}  // namespace

SteppedRun::SteppedRun(std::shared_ptr<const Scene> scene, const Registry& registry, RunOptions options,
                       const InterruptCheck& check)
    : scene_(std::move(scene)),
      sim_(*scene_, registry, with_pause(std::move(options), [this](long step) { return on_pause(step); })) {
  thread_ = std::thread([this] { work(); });
  try {
    setup_interrupted_ = !wait(check, true);
  } catch (...) {
    thread_.join();  // the run has ended: the error is what ended it
    throw;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  dynamic_ = !done_ && sim_.model().dynamic();
}

SteppedRun::~SteppedRun() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  sim_.request_stop();
  thread_.join();
}

void SteppedRun::work() {
  int code = 0;
  std::exception_ptr error;
  try {
    code = sim_.run();
  } catch (...) {
    error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  exit_code_ = code;
  error_ = error;
  done_ = true;
  cv_.notify_all();
}

bool SteppedRun::on_pause(long step) {
  std::unique_lock<std::mutex> lock(mutex_);
  reached_ = step;
  if (step < target_ && !stop_) return true;
  paused_ = true;
  cv_.notify_all();
  cv_.wait(lock, [&] { return step < target_ || stop_; });
  paused_ = false;
  return !stop_;
}

bool SteppedRun::wait(const InterruptCheck& check, bool stop_on_interrupt) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto arrived = [&] { return done_ || (paused_ && reached_ >= target_); };
  bool interrupted = false;
  while (!arrived()) {
    if (cv_.wait_for(lock, kPollInterval, arrived)) break;
    if (interrupted) continue;
    lock.unlock();
    interrupted = check && check();
    lock.lock();
    if (!interrupted) continue;
    if (stop_on_interrupt) {
      stop_ = true;
      sim_.request_stop();
      cv_.notify_all();
    } else {
      // Pause at the end of the step under way; the run can go on later.
      target_ = reached_ + 1;
    }
  }
  if (done_ && error_) std::rethrow_exception(error_);
  return !interrupted;
}

bool SteppedRun::advance(long n, const InterruptCheck& check) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_ || n <= 0) return true;
    // Step 0 is the initial state, not a step: from set-up, n steps end at step n.
    target_ = std::max<long>(reached_, 0) + n;
  }
  cv_.notify_all();
  if (!wait(check, !dynamic_)) return false;
  // At the scene's last step the run ends now, as the command's does: the
  // last frame, summary.json, done().
  bool last = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last = !done_ && reached_ >= sim_.summary().steps;
  }
  return last ? finish(check) : true;
}

bool SteppedRun::finish(const InterruptCheck& check) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return true;
    target_ = std::numeric_limits<long>::max();
  }
  cv_.notify_all();
  return wait(check, !dynamic_);
}

bool SteppedRun::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

long SteppedRun::step() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dynamic_ ? std::max<long>(reached_, 0) : -1;
}

int SteppedRun::exit_code() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return exit_code_;
}

}  // namespace pdsim
