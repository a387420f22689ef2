#include "pdsim/run/progress.hpp"

#include <cstdio>
#include <unistd.h>

#include "pdsim/util/format.hpp"

namespace pdsim {

Progress::Progress(std::string unit, long total, bool enabled)
    : unit_(std::move(unit)), total_(total), enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(long done, const std::string& extra) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 0.0;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.2 && done < total_) return;
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile_ || elapsed < 1.0) return;
    last_decile_ = decile;
  }
  last_ = now;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left = rate > 0 && total_ > 0 ? (total_ - done) / rate : -1.0;
  std::fprintf(stderr, "%s[%3.0f%%] %s %ld/%ld  %s %s/s  %s left%s%s", tty_ ? "\r\033[K" : "", 100.0 * fraction,
               unit_.c_str(), done, total_, format_sig(rate, 3).c_str(), unit_.c_str(),
               left >= 0 ? format_duration(left).c_str() : "?", extra.empty() ? "" : "  ", extra.c_str());
  if (!tty_) std::fputc('\n', stderr);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish(const std::string& message) {
  if (!enabled_) return;
  if (tty_ && printed_) std::fputs("\r\033[K", stderr);
  if (!message.empty()) std::fprintf(stderr, "%s\n", message.c_str());
  std::fflush(stderr);
}

}  // namespace pdsim
