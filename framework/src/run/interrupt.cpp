#include "pdsim/run/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace pdsim {

namespace {
std::atomic<int> g_signal{0};
// The first signal asks the run to stop after its current step; a second
// one (an impatient Ctrl-C) ends the process at once, as if no handler
// were installed.  Only async-signal-safe calls here.
extern "C" void on_signal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
}
}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // no EINTR in the writes of the final outputs
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return g_signal.load(); }
void clear_interrupt() { g_signal.store(0); }
void request_interrupt(int signal) { g_signal.store(signal); }

}  // namespace pdsim
