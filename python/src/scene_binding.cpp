// pdsim.Scene: a scene loaded and validated as `pdsim check` does.  The
// overrides are the command's `--set KEY=VALUE` / `--unset KEY` texts
// (python/pdsim/__init__.py turns a dict into them).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene.hpp"

namespace py = pybind11;

namespace pdsim::python {

PyScene wrap_scene(Scene* scene) {
  return PyScene{std::shared_ptr<const Scene>(scene)};
}

void bind_scene(py::module_& m) {
  py::class_<PyScene>(m, "Scene", "A validated scene (load_scene, scene_from_string).")
      .def_property_readonly("file", [](const PyScene& s) { return s.scene->file(); })
      .def_property_readonly("name", [](const PyScene& s) { return s.scene->section("scene").string("name"); })
      .def_property_readonly(
          "text", [](const PyScene& s) { return s.scene->resolved_text(); },
          "The resolved scene as TOML (resolved.toml, what `pdsim check` prints).")
      .def(
          "check", [](const PyScene& s) { return s.scene->warnings(); },
          "The diagnostics of a valid scene: its warnings (errors raise InputError when it is loaded).")
      .def("__repr__", [](const PyScene& s) { return "<pdsim.Scene " + s.scene->file() + ">"; });

  m.def(
      "_load_scene",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        // Built in place: a scene's typed specs point into its own tables.
        return wrap_scene(new Scene(load_scene(path, overrides, registry())));
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "_scene_from_string",
      [](const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
        return wrap_scene(new Scene(load_scene_text(text, name, overrides, registry())));
      },
      py::arg("text"), py::arg("name"), py::arg("overrides"));
}

}  // namespace pdsim::python
