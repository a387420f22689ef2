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
  void finish(const std::string& message = "");

 private:
  std::string unit_;
  long total_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = -1;
  bool printed_ = false;
};

}  // namespace pdsim
