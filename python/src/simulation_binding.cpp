// pdsim.Simulation: one scene's run, stepped from Python (SteppedRun), its
// fields as numpy arrays over the lattice cells.  The state fields
// (displacement, velocity, force, body forces, dilatation) are views of
// the model's own arrays, and the constant ones (position, volume, kind,
// grain, orientation) read-only views of arrays made once; each holds the
// Simulation as its base, so a view never outlives the memory it reads.
// Only damage, derived from the bond states, is a new array each time.
#include <csignal>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/scene/scene.hpp"
#include "stepped_run.hpp"

namespace py = pybind11;

namespace pdsim::python {

namespace {

struct PySimulation {
  std::unique_ptr<SteppedRun> run;
  Model& model() { return run->simulation().model(); }
  // Fields the model does not store per cell but that do not change during
  // a run, made once on first use so that they too are views.
  std::vector<double> position, volume, orientation;
  std::vector<int> grain;
};

SteppedRun::InterruptCheck interrupt_check() {
  return [] { return python_interrupted(); };
}

// Waits for the run without the GIL; raises KeyboardInterrupt when Ctrl-C
// stopped the wait (the run is then at the end of a step, or stopped).
void drive(const std::function<bool()>& wait) {
  bool completed = false;
  {
    py::gil_scoped_release release;
    completed = wait();
  }
  if (!completed) throw py::error_already_set();
}

// A (cells, 2) view of two per-cell arrays, x and y.  They are separate
// allocations, so the component stride is the distance between them: numpy
// only ever forms x + i and y + i, both inside their own arrays.
py::array vector_view(const py::object& owner, double* x, double* y, std::size_t cells) {
  const auto gap = reinterpret_cast<std::intptr_t>(y) - reinterpret_cast<std::intptr_t>(x);
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(cells), py::ssize_t{2}},
                   {static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(gap)}, x, owner);
}

py::array scalar_view(const py::object& owner, double* v, std::size_t cells) {
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(cells)}, {py::ssize_t{sizeof(double)}}, v, owner);
}

template <class T>
py::array read_only_view(const py::object& owner, const std::vector<T>& v, std::size_t cells) {
  const auto columns = static_cast<py::ssize_t>(v.size() / cells);
  py::array a =
      columns == 1
          ? py::array(py::dtype::of<T>(), {static_cast<py::ssize_t>(cells)}, {py::ssize_t{sizeof(T)}}, v.data(), owner)
          : py::array(py::dtype::of<T>(), {static_cast<py::ssize_t>(cells), columns},
                      {static_cast<py::ssize_t>(columns * sizeof(T)), py::ssize_t{sizeof(T)}}, v.data(), owner);
  a.attr("flags").attr("writeable") = false;  // derived from the lattice: writing would change nothing
  return a;
}

// A constant field, filled on first use: value(c, out) appends cell c's entries.
template <class T, class F>
const std::vector<T>& constant(std::vector<T>& cache, std::size_t cells, F&& value) {
  if (cache.empty()) {
    for (std::size_t c = 0; c < cells; ++c) value(static_cast<std::ptrdiff_t>(c), cache);
  }
  return cache;
}

std::vector<std::string> field_names(Model& m) {
  std::vector<std::string> names = {"displacement", "force", "position", "volume", "kind", "grain", "orientation_deg"};
  if (m.dynamic()) names.push_back("velocity");
  if (m.bonds.has_bond_state) names.push_back("damage");
  if (!m.fields.theta.empty()) names.push_back("dilatation");
  if (!m.fields.bx.empty()) names.push_back("body_force_total");
  return names;
}

py::object field(const py::object& self, const std::string& name) {
  auto& s = self.cast<PySimulation&>();
  Model& m = s.model();
  Fields& f = m.fields;
  const std::size_t n = m.grid.cells();
  if (name == "displacement") return vector_view(self, f.ux.data(), f.uy.data(), n);
  if (name == "force") return vector_view(self, f.fx.data(), f.fy.data(), n);
  if (name == "velocity" && m.dynamic()) return vector_view(self, f.vx.data(), f.vy.data(), n);
  if (name == "dilatation" && !f.theta.empty()) return scalar_view(self, f.theta.data(), n);
  if (name == "body_force_total" && !f.bx.empty()) return vector_view(self, f.bx.data(), f.by.data(), n);
  if (name == "position") {
    return read_only_view(self,
                          constant(s.position, n,
                                   [&](std::ptrdiff_t c, std::vector<double>& out) {
                                     const Vec2 x = m.grid.position(c);
                                     out.push_back(x.x);
                                     out.push_back(x.y);
                                   }),
                          n);
  }
  if (name == "volume") {
    return read_only_view(self,
                          constant(s.volume, n,
                                   [&](std::ptrdiff_t c, std::vector<double>& out) {
                                     out.push_back(m.grid.exists(c) ? m.cell_volume() : 0.0);
                                   }),
                          n);
  }
  if (name == "grain") {
    return read_only_view(
        self, constant(s.grain, n, [&](std::ptrdiff_t c, std::vector<int>& out) { out.push_back(m.grain_of(c)); }), n);
  }
  if (name == "orientation_deg") {
    return read_only_view(self,
                          constant(s.orientation, n,
                                   [&](std::ptrdiff_t c, std::vector<double>& out) {
                                     const auto g = static_cast<std::size_t>(m.grain_of(c));
                                     out.push_back(g < m.orientation_deg.size() ? m.orientation_deg[g] : 0.0);
                                   }),
                          n);
  }
  if (name == "kind") {
    py::array a(py::dtype::of<std::uint8_t>(), {static_cast<py::ssize_t>(n)}, {py::ssize_t{1}}, m.grid.kinds(), self);
    a.attr("flags").attr("writeable") = false;
    return a;
  }
  if (name == "damage" && m.bonds.has_bond_state) {
    // From the bond states when asked: a new array, not a view.
    const std::vector<double> phi = m.damage_index();
    return py::array_t<double>(static_cast<py::ssize_t>(n), phi.data());
  }
  std::string known;
  for (const auto& k : field_names(m)) known += (known.empty() ? "" : ", ") + k;
  throw py::key_error("no field '" + name + "' in this run (fields: " + known + ")");
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init([](const PyScene& scene, int threads, const std::string& out, bool overwrite, bool progress) {
             RunOptions ro;
             ro.out_dir = out;
             ro.write_outputs = !out.empty();
             ro.threads = threads;
             ro.overwrite = overwrite;
             ro.quiet = !progress;
             auto sim = std::make_unique<PySimulation>();
             bool interrupted = false;
             {
               py::gil_scoped_release release;
               sim->run = std::make_unique<SteppedRun>(scene.scene, registry(), ro, interrupt_check());
               interrupted = sim->run->setup_interrupted();
             }
             if (interrupted) throw py::error_already_set();
             return sim;
           }),
           py::arg("scene"), py::arg("threads"), py::arg("out"), py::arg("overwrite"), py::arg("progress"))
      .def("step",
           [](PySimulation& s, long n) {
             if (s.run->step() < 0) {
               throw InputError("solver '" + s.run->simulation().summary().solver +
                                "' is a static solver: it has no steps; run() solves to convergence");
             }
             drive([&] { return s.run->advance(n, interrupt_check()); });
           })
      .def("run", [](PySimulation& s) { drive([&] { return s.run->finish(interrupt_check()); }); })
      .def_property_readonly("done", [](PySimulation& s) { return s.run->done(); })
      .def_property_readonly("current_step", [](PySimulation& s) { return s.run->step(); })
      .def_property_readonly("time", [](PySimulation& s) { return s.run->simulation().time(); })
      .def_property_readonly("exit_code", [](PySimulation& s) { return s.run->exit_code(); })
      .def_property_readonly("points",
                             [](PySimulation& s) {
                               // The material points in the frames' order (row-major).
                               Model& m = s.model();
                               std::vector<std::ptrdiff_t> cells;
                               for (auto c : m.points) {
                                 if (m.grid.kind(c) == PointKind::Material) cells.push_back(c);
                               }
                               return py::array_t<std::ptrdiff_t>(static_cast<py::ssize_t>(cells.size()), cells.data());
                             })
      .def_property_readonly("grid_shape",
                             [](PySimulation& s) {
                               const Grid& g = s.model().grid;
                               return py::make_tuple(g.cells() / static_cast<std::size_t>(g.stride()), g.stride());
                             })
      .def("_field_names", [](PySimulation& s) { return field_names(s.model()); })
      .def("_field", &field)
      .def("_body_force",
           [](const py::object& self) {
             auto& s = self.cast<PySimulation&>();
             std::vector<double>& b = s.run->simulation().user_body_force();
             const std::size_t n = s.model().grid.cells();
             return vector_view(self, b.data(), b.data() + n, n);
           })
      .def("set_boundary_velocity",
           [](PySimulation& s, const std::string& name, std::pair<double, double> v) {
             s.run->simulation().set_boundary_velocity(name, v.first, v.second);
           })
      .def("_summary_json", [](PySimulation& s) { return summary_json(s.run->simulation().summary()); })
      .def("write_frame", [](PySimulation& s) { s.run->simulation().write_frame_now(); });
}

}  // namespace pdsim::python
