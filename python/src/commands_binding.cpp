// The module's counterparts of `pdsim compare`, `pdsim study` and
// `pdsim plugins`: the same library functions the commands call
// (run_comparison, run_study, the registry), their results as JSON text or
// plain values for python/pdsim/__init__.py to turn into dicts.
#include <iostream>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "pdsim/compare/compare_run.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/params/schema.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/study/runner.hpp"
#include "pdsim/study/study.hpp"

namespace py = pybind11;

namespace pdsim::python {

namespace {

py::dict schema_dict(const Schema& schema);

py::dict param_dict(const ParamSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["type"] = param_type_name(p.type);
  d["unit"] = p.unit;
  d["required"] = p.required;
  d["default"] = p.has_default() ? py::object(py::str(p.default_string())) : py::object(py::none());
  d["allowed"] = p.range_string();
  d["doc"] = p.doc;
  if (p.nested) d["keys"] = schema_dict(*p.nested);
  return d;
}

// The keys of a schema, as `pdsim plugins NAME` lists them: the
// variant-selecting key, the common keys, then each variant's own.
py::dict schema_dict(const Schema& schema) {
  py::dict out;
  py::list params;
  for (const auto& p : schema.params()) params.append(param_dict(p));
  out["parameters"] = params;
  if (const auto& disc = schema.discriminator()) {
    py::dict variants;
    for (const auto& [name, variant] : disc->variants) variants[py::str(name)] = schema_dict(variant);
    out["selector"] = disc->key;
    out["variants"] = variants;
  }
  return out;
}

// A scene for the comparison: with [reference] as written, or with the
// default reference added, as `pdsim compare` adds it (load_compare_scene).
std::shared_ptr<const Scene> compare_scene(const PyScene& s) {
  if (s.scene->has("reference")) return s.scene;
  registry().require(PluginKind::Reference, kDefaultReference);
  const std::string reference = std::string("reference.type=") + kDefaultReference;
  return wrap_scene(new Scene(load_scene_text(s.scene->resolved_text(), s.scene->file(), {reference}, registry())))
      .scene;
}

}  // namespace

void bind_commands(py::module_& m) {
  m.def(
      "_load_plugins",
      [](const std::string& bundled_dir, const std::vector<std::string>& extra) {
        load_plugin_search_path(registry(), plugin_search_path_from(bundled_dir, extra));
      },
      py::arg("bundled_dir"), py::arg("extra"));

  m.def("_plugins", [] {
    py::list out;
    for (const auto* p : registry().all()) {
      py::dict d;
      d["kind"] = kind_name(p->descriptor.kind);
      d["name"] = p->descriptor.name;
      d["library"] = p->library ? p->library_path.string() : std::string("<built-in>");
      d["description"] = p->descriptor.description;
      d["schema"] = schema_dict(p->descriptor.schema);
      out.append(d);
    }
    return out;
  });

  // (exit code, compare.json text or "" when nothing was compared, warnings)
  m.def(
      "_compare",
      [](const PyScene& s, const std::string& out, int threads, bool overwrite, bool quiet) {
        const auto scene = compare_scene(s);
        RunOptions ro;
        ro.out_dir = out;
        ro.write_outputs = !out.empty();
        ro.threads = threads;
        ro.overwrite = overwrite;
        ro.quiet = quiet;
        CompareOutcome c;
        run_interruptible([&] { c = run_comparison(*scene, registry(), ro); });
        return py::make_tuple(c.exit_code, c.compared ? comparison_json(c.report) : std::string(), c.warnings);
      },
      py::arg("scene"), py::arg("out"), py::arg("threads"), py::arg("overwrite"), py::arg("quiet"));

  // (exit code, output directory)
  m.def(
      "_run_study",
      [](const std::string& path, const std::vector<std::string>& overrides, const std::string& out, int threads,
         bool resume, bool verbose) {
        const Study study = load_study(path, overrides);
        StudyOptions so;
        so.out = out;
        so.threads = threads;
        so.resume = resume;
        so.verbose = verbose;
        so.program = "pdsim";
        StudyOutcome outcome;
        run_interruptible([&] { outcome = run_study(study, registry(), so, std::cerr); });
        return py::make_tuple(outcome.exit_code, outcome.dir.string());
      },
      py::arg("path"), py::arg("overrides"), py::arg("out"), py::arg("threads"), py::arg("resume"), py::arg("verbose"));
}

}  // namespace pdsim::python
