// The _pdsim extension: the C++ half of the pdsim package (python/pdsim/
// is the Python half).  Scenes, runs, comparisons, studies and plugins are
// the framework's own functions, the ones the `pdsim` command calls.
#include <chrono>
#include <csignal>
#include <exception>
#include <thread>

#include "bindings.hpp"
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/interrupt.hpp"

namespace py = pybind11;

namespace pdsim::python {

Registry& registry() {
  // Never destroyed: a plugin's code must stay loaded while any object it
  // made lives, and Python may free those after static destructors run.
  static Registry* r = new Registry();
  return *r;
}

bool python_interrupted() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

void run_interruptible(const std::function<void()>& fn) {
  std::exception_ptr error;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::atomic<bool> finished{false};
    std::thread worker([&] {
      try {
        fn();
      } catch (...) {
        error = std::current_exception();
      }
      finished = true;
    });
    while (!finished) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!interrupted && !finished && python_interrupted()) {
        interrupted = true;
        request_interrupt(SIGINT);  // the run stops after its current step, as on Ctrl-C in the command
      }
    }
    worker.join();
    if (interrupted) clear_interrupt();
  }
  if (error) std::rethrow_exception(error);
  if (interrupted) throw py::error_already_set();
}

}  // namespace pdsim::python

PYBIND11_MODULE(_pdsim, m) {
  using namespace pdsim::python;
  m.doc() = "pdsim: peridynamics for fracture in cubic crystals (docs/python.md)";
  m.attr("plugin_abi") = pdsim::kPluginAbiVersion;
  bind_errors(m);
  bind_scene(m);
  bind_simulation(m);
  bind_commands(m);
}
