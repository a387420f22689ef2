#pragma once
// One progress line on stderr for long runs: percentage, rate, time left.
// On a terminal it updates in place (at most a few times a second);
// otherwise it prints a line at every tenth of the run.
#include <chrono>
#include <string>

namespace pdsim {

class Progress {
 public:
  Progress(std::string unit, long total, bool enabled);
  // done: units finished so far (steps, iterations); extra: e.g. "residual 3e-5".
  void update(long done, const std::string& extra = "");
  // Statics: the share done and the time left come from the residual's
  // decay from its first value r0 towards the tolerance (log-linear), not
  // from the iteration limit.  A NaN residual shows progress without a
  // time left.
  void update_converging(long iteration, double residual, double tolerance, const std::string& extra = "");
  void finish(const std::string& message = "");

 private:
  std::string unit_;
  long total_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = -1;
  bool printed_ = false;
  double first_residual_ = -1.0;
  bool due(double fraction, bool done);
  void print(double fraction, const std::string& counted, const std::string& rate, double left,
             const std::string& extra);
};

// The share of a converging solve done, log(r0 / r) / log(r0 / tol) in
// [0, 1], and the seconds left after `elapsed` seconds at that rate of
// decay (-1 when it cannot be told: no decay yet, a NaN residual).
double converged_fraction(double r0, double residual, double tolerance);
double converging_time_left(double elapsed, double r0, double residual, double tolerance);

}  // namespace pdsim
