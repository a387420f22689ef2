#pragma once
// SIGINT / SIGTERM: the run finishes the current step, then writes a final
// frame, a checkpoint and a summary marked "interrupted" (exit 130 / 143).
namespace pdsim {

void install_interrupt_handlers();
// 0, or the signal that asked the run to stop.
int interrupt_signal();
void clear_interrupt();
void request_interrupt(int signal);  // for tests

}  // namespace pdsim
