#include "pdsim/run/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <ctime>

namespace pdsim {

namespace {
std::atomic<int> g_signal{0};
std::atomic<double> g_first_time{0.0};

double monotonic_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The first signal asks the run to stop after its current step; a later,
// impatient one (a second Ctrl-C) ends the process at once, as if no handler
// were installed.  Only async-signal-safe calls here.
extern "C" void on_signal(int sig) {
  const double now = monotonic_seconds();
  int expected = 0;
  if (g_signal.compare_exchange_strong(expected, sig)) {
    g_first_time.store(now);
    return;
  }
  if (second_signal_aborts(g_first_time.load(), now)) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
}
}  // namespace

bool second_signal_aborts(double first_time, double time) {
  // `timeout` sends its signal to the child and then to the whole process
  // group, so the child sees it twice within microseconds: that is one
  // request, not an impatient user.
  return time - first_time >= kDuplicateSignalWindow;
}

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // Neither handler interrupts the other between recording the first signal
  // and its time.
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART;  // no EINTR in the writes of the final outputs
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() {
  return g_signal.load();
}
void clear_interrupt() {
  g_signal.store(0);
}
void request_interrupt(int signal) {
  g_signal.store(signal);
}

}  // namespace pdsim
