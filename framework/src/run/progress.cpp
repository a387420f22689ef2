#include "pdsim/run/progress.hpp"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pdsim/util/format.hpp"

namespace pdsim {

Progress::Progress(std::string unit, long total, bool enabled)
    : unit_(std::move(unit)), total_(total), enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

bool Progress::due(double fraction, bool done) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.2 && !done) return false;
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile_ || elapsed < 1.0) return false;
    last_decile_ = decile;
  }
  last_ = now;
  return true;
}

void Progress::print(double fraction, const std::string& counted, const std::string& rate, double left,
                     const std::string& extra) {
  std::fprintf(stderr, "%s[%3.0f%%] %s  %s  %s left%s%s", tty_ ? "\r\033[K" : "", 100.0 * fraction, counted.c_str(),
               rate.c_str(), left >= 0 ? format_duration(left).c_str() : "?", extra.empty() ? "" : "  ", extra.c_str());
  if (!tty_) std::fputc('\n', stderr);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::update(long done, const std::string& extra) {
  if (!enabled_) return;
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 0.0;
  if (!due(fraction, done >= total_)) return;
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left = rate > 0 && total_ > 0 ? (total_ - done) / rate : -1.0;
  print(fraction, unit_ + " " + std::to_string(done) + "/" + std::to_string(total_),
        format_sig(rate, 3) + " " + unit_ + "/s", left, extra);
}

void Progress::update_converging(long iteration, double residual, double tolerance, const std::string& extra) {
  if (!enabled_) return;
  if (first_residual_ < 0 && std::isfinite(residual) && residual > 0) first_residual_ = residual;
  const double fraction = converged_fraction(first_residual_, residual, tolerance);
  if (!due(std::max(fraction, 0.0), false)) return;
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double rate = elapsed > 0 ? iteration / elapsed : 0.0;
  print(std::max(fraction, 0.0), unit_ + " " + std::to_string(iteration) + " (at most " + std::to_string(total_) + ")",
        format_sig(rate, 3) + " " + unit_ + "/s", converging_time_left(elapsed, first_residual_, residual, tolerance),
        extra);
}

double converged_fraction(double r0, double residual, double tolerance) {
  if (!(r0 > 0) || !(residual > 0) || !(tolerance > 0) || !std::isfinite(residual)) return -1.0;
  if (residual <= tolerance) return 1.0;
  if (r0 <= tolerance) return 1.0;
  return std::clamp(std::log(r0 / residual) / std::log(r0 / tolerance), 0.0, 1.0);
}

double converging_time_left(double elapsed, double r0, double residual, double tolerance) {
  const double f = converged_fraction(r0, residual, tolerance);
  if (f <= 0.0 || !(elapsed > 0)) return -1.0;
  return elapsed * (1.0 - f) / f;
}

void Progress::finish(const std::string& message) {
  if (!enabled_) return;
  if (tty_ && printed_) std::fputs("\r\033[K", stderr);
  if (!message.empty()) std::fprintf(stderr, "%s\n", message.c_str());
  std::fflush(stderr);
}

}  // namespace pdsim
