// pvtc.open() and the Container: `pvtc info --json`, `pvtc decode` of one step, a group's payload and
// `pvtc verify --json`, each a call into container/.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "codec/profile.h"
#include "container/decode.h"
#include "container/json_report.h"
#include "container/verify.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "util/error.h"

namespace pvtc::python {

std::shared_ptr<const ContainerReader> Container::get() const {
  if (!reader) throw UsageError(name + ": the container is closed");
  return reader;
}

std::shared_ptr<const ContainerReader> reader_of(const py::object& container, std::string* name) {
  if (py::isinstance<Container>(container)) {
    const Container& c = container.cast<const Container&>();
    if (name) *name = c.name;
    return c.get();
  }
  if (!is_path(container))
    throw py::type_error("expected a pvtc.Container or the path of a container file, got " +
                         std::string(py::str(container.get_type().attr("__name__"))));
  const std::string path = fspath(container);
  if (name) *name = path;
  py::gil_scoped_release unlocked;
  return std::make_shared<const ContainerReader>(ContainerReader::open(path));
}

namespace {

Container open_container(const py::object& path) {
  Container c;
  c.reader = reader_of(path, &c.name);
  return c;
}

py::array_t<uint8_t> decode(const Container& c, uint32_t step, const std::string& profile, bool ccc) {
  const auto reader = c.get();
  const ContainerHeader& h = reader->header();
  const DecodeOptions d = decode_options_for(h, profile, !ccc);
  std::vector<uint8_t> voxels;
  {
    py::gil_scoped_release unlocked;
    voxels = decode_step(*reader, step, d);
  }
  return to_numpy(std::move(voxels), {py::ssize_t(h.extent.z), py::ssize_t(h.extent.y), py::ssize_t(h.extent.x)});
}

py::array_t<uint8_t> group_payload(const Container& c, uint32_t group) {
  const auto reader = c.get();
  if (group >= reader->group_count())
    throw UsageError("group " + std::to_string(group) + ": " + c.name + " has " +
                     std::to_string(reader->group_count()) + " groups");
  std::vector<uint8_t> payload;
  {
    py::gil_scoped_release unlocked;
    payload = reader->read_group(group);
  }
  const py::ssize_t n = py::ssize_t(payload.size());
  return to_numpy(std::move(payload), {n});
}

py::object verify(const Container& c) {
  const auto reader = c.get();
  std::string report;
  {
    py::gil_scoped_release unlocked;
    report = verify_json(verify_container(reader->path()), c.name);
  }
  return json_to_python(report);
}

}  // namespace

void register_container(py::module_& m) {
  // pybind11 copies docstrings; the profile names come from the table (codec/profile.h).
  const std::string decode_doc =
      "One step decoded under a decode profile (auto: the one the file was encoded for; " + profile_names() +
      ") as a (Z, Y, X) uint8 array; E-PVTC values are CCC-corrected unless ccc=False (pvtc decode --no-ccc). The "
      "array holds the decoder's buffer itself: no copy.";
  py::class_<Container>(m, "Container",
                        "An open container file (pvtc.open). Its methods read the file; close() or a with block "
                        "ends the use of it.")
      .def_property_readonly(
          "info", [](const Container& c) { return json_to_python(info_json(*c.get(), c.name)); },
          "The header, the groups and the ratios: a dict as `pvtc info --json` prints it")
      .def_property_readonly(
          "steps", [](const Container& c) { return c.get()->header().steps; }, "Time steps in the file")
      .def_property_readonly(
          "groups", [](const Container& c) { return c.get()->group_count(); }, "Groups in the file")
      .def_property_readonly(
          "shape",
          [](const Container& c) {
            const ContainerHeader& h = c.get()->header();
            return py::make_tuple(h.steps, h.extent.z, h.extent.y, h.extent.x);
          },
          "(T, Z, Y, X), the shape of the animation")
      .def_property_readonly(
          "format", [](const Container& c) { return std::string(to_string(c.get()->header().format)); },
          "raw, pvtc or epvtc")
      .def_property_readonly("path", [](const Container& c) { return c.name; })
      .def("decode", &decode, py::arg("step"), py::arg("profile") = "auto", py::arg("ccc") = true, decode_doc.c_str())
      .def("group_bytes", &group_payload, py::arg("group"),
           "The payload of a group after stage 1 (checksum verified, LZO undone) as a 1-D uint8 array")
      .def("verify", &verify,
           "Every checksum and LZO stream of the file: a dict as `pvtc verify --json` prints it (result OK, "
           "DAMAGED or NOT A CONTAINER, with every problem)")
      .def(
          "close", [](Container& c) { c.reader.reset(); }, "Ends the use of the file (calls in flight finish)")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](Container& c, py::args) { c.reader.reset(); })
      .def("__repr__", [](const Container& c) {
        if (!c.reader) return "<pvtc.Container " + c.name + " (closed)>";
        const ContainerHeader& h = c.reader->header();
        return "<pvtc.Container " + c.name + ": " + std::string(to_string(h.format)) + " " + h.extent.to_string() +
               ", " + std::to_string(h.steps) + " steps>";
      });
  m.def("open", &open_container, py::arg("path"),
        "Opens a container file (header and index checked; pvtc.FileError naming the problem otherwise)");
}

}  // namespace pvtc::python
