// The Python module `pvtc` (docs/python.md): the codec, the container, both renderers, the metrics and the
// validator over numpy arrays. The library's error kinds (util/error.h) become Python exceptions that also
// are the built-in class a caller would catch: FileError an OSError, UsageError a ValueError,
// UnsupportedError a RuntimeError; each carries the library's message.
#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "util/error.h"

namespace pvtc::python {

py::object json_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

bool is_path(const py::object& o) { return py::isinstance<py::str>(o) || py::hasattr(o, "__fspath__"); }

std::string fspath(const py::object& o) { return py::str(py::module_::import("os").attr("fspath")(o)); }

}  // namespace pvtc::python

PYBIND11_MODULE(pvtc, m) {
  namespace py = pybind11;
  using namespace pvtc::python;
  m.doc() = "PVTC: animated volume compression (PVTC, E-PVTC), an OpenGL renderer and a bit-exact CPU reference";
  m.attr("__version__") = PVTC_VERSION;

  static py::exception<pvtc::FileError> file_error(m, "FileError", PyExc_OSError);
  static py::exception<pvtc::UsageError> usage_error(m, "UsageError", PyExc_ValueError);
  static py::exception<pvtc::UnsupportedError> unsupported_error(m, "UnsupportedError", PyExc_RuntimeError);
  file_error.attr("__doc__") =
      "An input that cannot be read, is malformed or corrupt, or an output that cannot be written";
  usage_error.attr("__doc__") = "A bad argument value or an inconsistent combination of arguments";
  unsupported_error.attr("__doc__") = "A needed feature is missing (no EGL display, OpenGL 4.5, an extension)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pvtc::FileError& e) {
      PyErr_SetString(file_error.ptr(), e.what());
    } catch (const pvtc::UsageError& e) {
      PyErr_SetString(usage_error.ptr(), e.what());
    } catch (const pvtc::UnsupportedError& e) {
      PyErr_SetString(unsupported_error.ptr(), e.what());
    }
  });

  register_container(m);
  register_encode(m);
  register_render(m);
  register_compare(m);
  register_driver(m);
}
