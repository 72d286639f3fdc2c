// pvtc.encode(): an array (or any file `pvtc encode` reads) into a container, through container/write.h as
// `pvtc encode` does, so the same input and options give the same file, byte for byte.
#include <filesystem>
#include <optional>
#include <utility>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "codec/format.h"
#include "codec/profile.h"
#include "container/header_bytes.h"
#include "container/part.h"
#include "container/write.h"
#include "io/animation_stream.h"
#include "io/load.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "request/encode_request.h"
#include "util/error.h"

namespace pvtc::python {
namespace {

py::object encode(const py::object& data, const py::object& path, const std::string& format, const std::string& quality,
                  const std::string& lzo, const std::string& profile, const std::string& ccc, bool even_precision,
                  const std::array<double, 3>& spacing, const std::optional<std::pair<uint32_t, uint32_t>>& part,
                  const std::string& footprint, uint32_t group_steps) {
  const request::EncodeRequest request{format, quality, profile, ccc, lzo, even_precision, footprint, group_steps};
  const EncodeOptions opt = request::encode_options(request);
  const Stage1 stage1 = request::stage1(request);
  const std::string output = fspath(path);
  std::optional<PartSpec> spec;
  if (part) {
    if (part->first == 0 || part->first > part->second)
      throw FieldError("{part} must be (k, n) with 1 <= k <= n, not (" + std::to_string(part->first) + ", " +
                       std::to_string(part->second) + ")");
    spec = PartSpec{part->first, part->second};
  }
  std::string input = "the array";
  std::string input_id;
  const bool from_file = is_path(data);
  // As `pvtc encode`: a file's values the container cannot hold are the file's fault, an array's the caller's.
  auto write = [&](const StepSource& source) {
    if (source.steps == 0) throw FileError(input, "holds no time steps");
    if (std::string problem = container_layout::header_problem(header_for(source, opt, stage1)); !problem.empty()) {
      if (from_file) throw FileError(input, "cannot be stored in a container: " + problem);
      throw UsageError(input + " cannot be stored in a container: " + problem);
    }
    if (spec)
      write_part(output, source, opt, stage1, *spec, input_id);
    else
      write_stream(output, source, opt, stage1);
  };
  if (from_file) {
    input = fspath(data);
    std::error_code ec;
    if (std::filesystem::equivalent(input, output, ec))
      throw UsageError("the output " + output + " is the input itself; choose another name");
    py::gil_scoped_release unlocked;
    // A file streams a step at a time, as in `pvtc encode` (io/animation_stream.h).
    io::AnimationStream stream = io::AnimationStream::open(input, {});
    input_id = stream.input_id();
    write({stream.extent(), stream.spacing(), stream.range(), stream.step_count(),
           [&](uint32_t t) { return stream.step(t); }});
  } else {
    Animation anim = animation_from_array(as_array(data, "data"), Spacing3{spacing[0], spacing[1], spacing[2]});
    input_id = "an array of " + anim.extent.to_string() + " x " + std::to_string(anim.step_count()) + " steps";
    py::gil_scoped_release unlocked;
    write({anim.extent, anim.spacing, anim.range, anim.step_count(), [&](uint32_t t) { return anim.steps.at(t); }});
  }
  if (spec) return py::none();  // a part file is no container: pvtc.merge makes one of the parts
  Container c;
  c.reader = reader_of(path, &c.name);
  return py::cast(std::move(c));
}

Container merge(const std::vector<py::object>& parts, const py::object& path) {
  std::vector<std::filesystem::path> files;
  for (const auto& p : parts) files.emplace_back(fspath(p));
  const std::filesystem::path out = fspath(path);  // with the GIL: fspath calls into Python
  {
    py::gil_scoped_release unlocked;
    merge_parts(files, out);
  }
  Container c;
  c.reader = reader_of(path, &c.name);
  return c;
}

}  // namespace

void register_encode(py::module_& m) {
  const request::EncodeRequest d;  // the defaults, pvtc encode's
  m.def("encode", &encode, py::arg("data"), py::arg("path"), py::arg("format") = d.format,
        py::arg("quality") = d.quality, py::arg("lzo") = d.lzo, py::arg("profile") = d.profile, py::arg("ccc") = d.ccc,
        py::arg("even_precision") = d.even_precision, py::arg("spacing") = std::array<double, 3>{1, 1, 1},
        py::arg("part") = std::optional<std::pair<uint32_t, uint32_t>>{}, py::arg("footprint") = d.footprint,
        py::arg("group_steps") = d.group_steps,
        "Encodes an animation into a container file and returns it opened, as `pvtc encode`: data is a "
        "(T, Z, Y, X) or (Z, Y, X) array (uint8 kept as it is; int16, uint16, float32, float64 normalised to "
        "0..255 over the whole animation, SPEC §1) or the path of any file pvtc encode reads. format raw, pvtc, "
        "epvtc or astc; quality fast, high or max; lzo none, fast or best; profile: the decoder the encoder optimises "
        "for; ccc exact or thesis (E-PVTC); spacing (x, y, z) for an array. The file is written atomically. "
        "part=(k, n), 1 <= k <= n: write part k of n of the groups to a part file instead (returns None); "
        "pvtc.merge joins the n parts into the container one encode writes, byte for byte. astc only: footprint "
        "'WxH' (4x4 to 12x12) or 'WxHxD' (3x3x3 to 6x6x6) and group_steps 3 (R, G, B) or 4 (R, G, B, A), as "
        "pvtc encode --footprint and --group-steps.");
  m.def("merge", &merge, py::arg("parts"), py::arg("path"),
        "Joins the part files of pvtc.encode(..., part=(k, n)) (or pvtc encode --part K/N), in any order, into "
        "the container at path (atomically) and returns it opened. Refuses (ValueError) a missing, duplicate or "
        "mismatched part, naming it; a damaged one is a FileError (an OSError) naming the file.");
}

}  // namespace pvtc::python
