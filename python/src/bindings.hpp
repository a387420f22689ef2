#pragma once
// Shared by the files of the _pdsim extension (python/src/): the registry
// of plugins, scenes as Python objects, waiting without the GIL, and the
// binding functions each file defines.
#include <functional>
#include <memory>

#include <pybind11/pybind11.h>

namespace pdsim {
class Registry;
class Scene;
}  // namespace pdsim

namespace pdsim::python {

// The plugins of the module: loaded once (load_plugins), never unloaded,
// since objects made by a plugin may live as long as the interpreter.
Registry& registry();

// A loaded scene; Simulations share it, since they keep a reference.
struct PyScene {
  std::shared_ptr<const Scene> scene;
};

// Owns a scene made with `new Scene(load_scene(...))` (never moved).
PyScene wrap_scene(Scene* scene);

// True when Ctrl-C (any pending Python signal) arrived; the Python error is
// then set, to be raised with pybind11::error_already_set.  Called without
// the GIL, from a wait.
bool python_interrupted();

// Runs fn on a thread of its own without the GIL, looking for Ctrl-C while
// it runs; on Ctrl-C it asks the run to stop as SIGINT does for the
// command (pdsim/run/interrupt.hpp), waits, and raises KeyboardInterrupt.
// What fn throws is rethrown here.
void run_interruptible(const std::function<void()>& fn);

void bind_errors(pybind11::module_& m);
void bind_scene(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_commands(pybind11::module_& m);

}  // namespace pdsim::python
