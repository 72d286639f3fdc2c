// The pieces of the Python module `pvtc` (python/module.cpp puts them together): each register_*() adds one
// part of the API, each a thin layer over the libraries with the CLI's names and defaults (docs/python.md).
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "container/container.h"

namespace pvtc::python {

namespace py = pybind11;

// A dict (or list) from JSON text, through Python's json module: the library's reports as they print.
py::object json_to_python(const std::string& text);

// Whether an argument is a path (str or os.PathLike), and the path it names.
bool is_path(const py::object& o);
std::string fspath(const py::object& o);

// The Python Container: an open ContainerReader, shared with the calls in flight so that close() or the
// object's end never pulls the file from under a call that runs without the GIL.
struct Container {
  std::shared_ptr<const ContainerReader> reader;
  std::string name;  // the path as given, how reports name the file
  // The open reader; UsageError once closed.
  std::shared_ptr<const ContainerReader> get() const;
};

// A Container argument, or a path to open.
std::shared_ptr<const ContainerReader> reader_of(const py::object& container, std::string* name = nullptr);

void register_container(py::module_& m);  // open(), Container
void register_encode(py::module_& m);     // encode()
void register_render(py::module_& m);     // render(), transfer_functions()
void register_compare(py::module_& m);    // compare(), quality()
void register_driver(py::module_& m);     // probe(), conform()

}  // namespace pvtc::python
