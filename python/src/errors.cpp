// pdsim.InputError (a ValueError), pdsim.NumericalError and
// pdsim.OutputError, with the command's messages: an InputError's text is
// its messages one per line, as `pdsim` prints them (file:line:col and the
// dotted key included), and `messages` lists them.
#include <string>

#include "bindings.hpp"
#include "pdsim/core/errors.hpp"

namespace py = pybind11;

namespace pdsim::python {

namespace {

PyObject* g_input_error = nullptr;
PyObject* g_numerical_error = nullptr;
PyObject* g_output_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("pdsim.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::handle(type);  // the module holds the reference; the type lives as long as it
  return type;
}

void raise_input_error(const InputError& e) {
  std::string text;
  py::list messages;
  for (const auto& msg : e.messages()) {
    if (!text.empty()) text.push_back('\n');
    text += msg;
    messages.append(msg);
  }
  if (e.messages().empty()) text = e.what();
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(text);
  error.attr("messages") = messages;
  PyErr_SetObject(g_input_error, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_input_error = new_exception(m, "InputError", PyExc_ValueError,
                                "Invalid input (scene, override, plugin): the `pdsim` command's exit 2. "
                                "str() is its messages, one per line; .messages lists them.");
  g_numerical_error = new_exception(m, "NumericalError", PyExc_RuntimeError,
                                    "The run failed numerically (NaN, Inf, instability): the command's exit 3. "
                                    "The message names the step, the point and the field.");
  g_output_error = new_exception(m, "OutputError", PyExc_OSError, "An output file or directory could not be written.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const NumericalError& e) {
      PyErr_SetString(g_numerical_error, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(g_output_error, e.what());
    }
  });
}

}  // namespace pdsim::python
