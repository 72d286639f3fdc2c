// pvtc.render(): one step of a container through the OpenGL slice renderer (gl), the CPU reference
// (reference; bit-exact with gl on llvmpipe) or the double-precision ideal renderer (ideal), the same library
// calls and the same scene as `pvtc render`, so the image equals its PNG pixel for pixel.
#include <algorithm>
#include <optional>
#include <span>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "codec/profile.h"
#include "compare/image.h"
#include "container/container.h"
#include "gpu/probe.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "io/load.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "reference/ideal_renderer.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/error.h"

namespace pvtc::python {
namespace {

struct RenderArgs {
  uint32_t step = 0;
  std::string renderer;
  reference::SceneParams scene;
  std::string tf;
  gpu::ContextOptions gl;                         // device and driver
  const reference::DriverModel* model = nullptr;  // the reference's arithmetic
  std::string texture, slice_range, ideal;
  double march_step = 0.25;
};

void require_one_of(const std::string& what, const std::string& value, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  throw UsageError(what + " must be one of " + list + ", not '" + value + "'");
}

// `original`: the ideal renderer's step of the uncompressed data.
std::vector<uint8_t> render_rgba8(const ContainerReader& reader, const RenderArgs& a, std::span<const float> original,
                                  reference::Scene& scene) {
  const ContainerHeader& h = reader.header();
  if (a.step >= h.steps)
    throw UsageError("step " + std::to_string(a.step) + ": " + reader.path().string() + " has " +
                     std::to_string(h.steps) + " steps");
  const reference::TransferFunction tf = reference::resolve_transfer_function(a.tf);
  scene = reference::make_scene(h.extent, h.spacing, tf, a.scene);
  const uint32_t channel = channel_of_step(h.format, a.step);
  if (a.renderer == "ideal") {
    reference::IdealOptions io;
    io.integration = a.ideal == "march" ? reference::IdealIntegration::RayMarch : reference::IdealIntegration::Slices;
    io.march_step = a.march_step;
    return reference::to_rgba8(reference::render_ideal(scene, tf, original, h.range, io));
  }
  // Read, not mapped (ContainerReader::load_group): in a long-lived interpreter another process truncating the
  // file mid-render must be a FileError, not a SIGBUS that ends the session.
  const std::vector<uint8_t> payload = reader.read_group(group_of_step(h.format, a.step));
  if (a.renderer == "reference") {
    // The driver model's whole arithmetic, its S3TC decoder included, so the image equals that driver's;
    // decoded on demand, as pvtc render does (only the blocks that samples outside empty bricks read).
    reference::RenderOptions ro;
    ro.model = *a.model;
    reference::check_renders(ro.model, scene.width, scene.height);
    ro.range = a.slice_range == "embree" ? reference::SliceRangeMethod::Embree
               : a.slice_range == "all"  ? reference::SliceRangeMethod::All
                                         : reference::SliceRangeMethod::Analytic;
    const reference::FrameGroup group{h.format, h.extent, payload, channel};
    return reference::render_frame(scene, group, ro);
  }
  gpu::GlContext ctx(a.gl);
  if (a.texture == "vtc" && h.format == Format::Raw)
    throw UsageError("texture='vtc' is for PVTC/E-PVTC files; " + reader.path().string() + " is raw");
  gpu::GroupTexture texture(ctx, h.format, h.extent, a.texture == "vtc" ? Layout::VtcBricks : Layout::BlockArray);
  gpu::SliceRenderer renderer(ctx, scene);
  texture.upload(payload);
  return renderer.render(texture, channel);
}

py::array_t<uint8_t> render(const py::object& container, uint32_t step, const std::string& renderer,
                            const std::array<double, 3>& rotate, const std::array<uint32_t, 2>& size, uint32_t slices,
                            const std::string& tf, double scale, const std::string& layers,
                            const std::optional<std::string>& ccc, int device, const std::string& driver,
                            const std::string& texture, const std::string& slice_range, const py::object& original,
                            const std::string& ideal, double march_step, const std::string& reference_model) {
  RenderArgs a;
  a.step = step;
  a.renderer = renderer;
  require_one_of("renderer", renderer, {"gl", "reference", "ideal"});
  require_one_of("texture", texture, {"array", "vtc"});
  require_one_of("slice_range", slice_range, {"analytic", "embree", "all"});
  require_one_of("ideal", ideal, {"slices", "march"});
  if (texture == "vtc" && renderer != "gl")
    throw UsageError("texture='vtc' applies to renderer='gl' only (the reference models the 2D-array path)");
  a.gl.device = device;
  a.gl.driver = gpu::parse_mesa_driver(driver);
  a.model = reference_model.empty() ? &gpu::default_model(a.gl.driver) : &reference::driver_model(reference_model);
  if (size[0] == 0 || size[1] == 0) throw UsageError("size must be (width, height) of at least one pixel");
  const auto layer_mode = reference::parse_layer_interpolation(layers);
  if (!layer_mode) throw UsageError("layers must be fixed8 or float, not '" + layers + "'");
  std::string name;
  const auto reader = reader_of(container, &name);
  const ContainerHeader& h = reader->header();
  std::optional<CccFormula> ccc_formula;
  if (ccc) {
    ccc_formula = parse_ccc(*ccc);
    if (!ccc_formula) throw UsageError("ccc must be exact or thesis, not '" + *ccc + "'");
  }
  a.scene.rotation_deg = rotate;
  a.scene.scale = scale;
  a.scene.width = size[0];
  a.scene.height = size[1];
  a.scene.slices = slices;
  a.scene.layers = *layer_mode;
  a.scene.ccc = ccc_formula.value_or(h.encoding.ccc);
  a.scene.step = step;
  a.tf = tf;
  a.texture = texture;
  a.slice_range = slice_range;
  a.ideal = ideal;
  a.march_step = march_step;

  FloatAnimation orig;
  std::span<const float> original_step;
  if (renderer == "ideal") {
    if (original.is_none()) throw UsageError("renderer='ideal' needs original= (the uncompressed data or its path)");
    std::string what = "original";
    bool one_step = false;  // a (Z, Y, X) array: the step to render itself
    if (is_path(original)) {
      what = fspath(original);
      py::gil_scoped_release unlocked;
      orig = io::load_float(what);
    } else {
      const py::array array = as_array(original, "original");
      one_step = array.ndim() == 3;
      orig = float_animation_from_array(array, h.spacing);
    }
    if (orig.extent != h.extent)
      throw UsageError(what + " is " + orig.extent.to_string() + ", " + name + " is " + h.extent.to_string());
    if (!one_step && step >= orig.step_count())
      throw UsageError(what + " has " + std::to_string(orig.step_count()) + " steps, step is " + std::to_string(step));
    original_step = orig.steps[one_step ? 0 : step];
  }
  std::vector<uint8_t> rgba;
  {
    py::gil_scoped_release unlocked;
    reference::Scene scene;
    rgba = render_rgba8(*reader, a, original_step, scene);
    compare::flip_rows(rgba, size_t(scene.width) * 4);  // row 0 at the top, as the image file `pvtc render` writes
  }
  return to_numpy(std::move(rgba), {py::ssize_t(size[1]), py::ssize_t(size[0]), 4});
}

}  // namespace

void register_render(py::module_& m) {
  m.def("render", &render, py::arg("container"), py::arg("step") = 0, py::arg("renderer") = "gl",
        py::arg("rotate") = std::array<double, 3>{0, 0, 0}, py::arg("size") = std::array<uint32_t, 2>{512, 512},
        py::arg("slices") = 0, py::arg("tf") = "vorticity", py::arg("scale") = 1.0, py::arg("layers") = "fixed8",
        py::arg("ccc") = py::none(), py::arg("device") = -1, py::arg("driver") = "auto", py::arg("texture") = "array",
        py::arg("slice_range") = "analytic", py::arg("original") = py::none(), py::arg("ideal") = "slices",
        py::arg("march_step") = 0.25, py::arg("reference_model") = "",
        "Renders one step of a container (a pvtc.Container or a path) as `pvtc render` does and returns the "
        "(H, W, 4) uint8 RGBA image, row 0 at the top (as the PNG). renderer: gl (OpenGL slice renderer), "
        "reference (CPU, bit-exact with gl under the driver's model: llvmpipe, softpipe) or ideal (double precision "
        "from original=, the "
        "uncompressed data as an array, (Z, Y, X) for this step or (T, Z, Y, X), or its path). rotate: degrees "
        "about X, Y, Z; size: (width, height); slices: 0 for the volume's diagonal; tf: a preset "
        "(pvtc.transfer_functions()) or a JSON file; ccc: exact or thesis (default: the file's); device: EGL "
        "device index, -1 for Mesa's surfaceless platform; driver: auto, llvmpipe or softpipe (Mesa's software "
        "drivers, surfaceless); reference_model: the driver model the reference follows (default: the driver's).");
  m.def("transfer_functions", &reference::transfer_preset_names, "The transfer-function presets, by name");
}

}  // namespace pvtc::python
