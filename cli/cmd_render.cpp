// pvtc render: one step of a container file through the GL slice renderer (SPEC §6) or the CPU reference
// renderer (SPEC §8, bit-exact with GL on llvmpipe) into an RGBA8 image. Both take the same Scene.
#include <chrono>
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/gl_options.h"
#include "cli/scene_options.h"
#include "compare/image_io.h"
#include "container/container.h"
#include "gpu/gl.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "io/load.h"
#include "reference/ideal_renderer.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, output = "render.png", renderer = "gl";
  SceneOptions scene;
  GlOptions gl;
  std::string range = "analytic", original, ideal = "slices", texture = "array", reference_model;
  double march_step = 0.25;
};

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("FILE", a->input, "Container file (pvtc encode/import)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", a->output, "Output image (PNG, EXR, ...; written atomically)")->capture_default_str();
  app.add_option("--renderer", a->renderer,
                 "Renderer: gl (the OpenGL slice renderer), reference (the CPU renderer; equals gl on llvmpipe) or "
                 "ideal (double precision from --original, no quantisation)")
      ->capture_default_str()
      ->check(CLI::IsMember({"gl", "reference", "ideal"}));
  add_scene_options(app, a->scene);
  add_gl_options(app, a->gl);
  app.add_option("--texture", a->texture,
                 "gl, PVTC/E-PVTC: array (GL_TEXTURE_2D_ARRAY, every driver; bit-exact with the reference on "
                 "llvmpipe) or vtc (GL_TEXTURE_3D in NV_texture_compression_vtc's brick order, where exposed)")
      ->capture_default_str()
      ->check(CLI::IsMember({"array", "vtc"}));
  app.add_option("--reference-model", a->reference_model,
                 "reference: the driver model whose arithmetic it follows (" + reference::driver_model_names() +
                     "; default: the --driver's, llvmpipe for auto)");
  app.add_option("--slice-range", a->range,
                 "reference: how each pixel finds its slices: analytic, embree or all (the same image; speed only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"analytic", "embree", "all"}));
  app.add_option("--original", a->original,
                 "ideal: the original (uncompressed, e.g. float NRRD) data the container was made from")
      ->check(CLI::ExistingPath);
  app.add_option("--ideal", a->ideal, "ideal: slices (the scene's slices, in double) or march (ray marching)")
      ->capture_default_str()
      ->check(CLI::IsMember({"slices", "march"}));
  app.add_option("--march-step", a->march_step, "ideal march: step in voxel spacings")->capture_default_str();
  return [a] {
    if (a->texture == "vtc" && a->renderer != "gl")
      throw UsageError("--texture vtc applies to --renderer gl only (the reference models the 2D-array path)");
    const ContainerReader reader = ContainerReader::open(a->input);
    const ContainerHeader& h = reader.header();
    const reference::Scene scene = make_scene(a->scene, h, a->input);
    const uint32_t width = scene.width, height = scene.height;

    using clock = std::chrono::steady_clock;
    const auto ms = [](clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    const uint32_t channel = channel_of_step(h.format, a->scene.step);
    std::vector<uint8_t> rgba;
    std::string device, timing;
    const auto t0 = clock::now();
    const std::vector<uint8_t> payload = reader.read_group(group_of_step(h.format, a->scene.step));
    const auto t1 = clock::now();
    if (a->renderer == "ideal") {
      if (a->original.empty()) throw UsageError("--renderer ideal needs --original FILE (the uncompressed data)");
      const FloatAnimation orig = io::load_float(a->original);
      if (orig.extent != h.extent)
        throw FileError(a->original, "is " + orig.extent.to_string() + ", " + a->input + " is " + h.extent.to_string());
      if (a->scene.step >= orig.step_count())
        throw FileError(a->original, "has " + std::to_string(orig.step_count()) + " steps, --step is " +
                                         std::to_string(a->scene.step));
      const auto t2 = clock::now();
      reference::IdealOptions io;
      io.integration = a->ideal == "march" ? reference::IdealIntegration::RayMarch : reference::IdealIntegration::Slices;
      io.march_step = a->march_step;
      rgba = reference::to_rgba8(reference::render_ideal(scene, reference::resolve_transfer_function(a->scene.tf),
                                                         orig.steps[a->scene.step], h.range, io));
      const auto t3 = clock::now();
      device = "ideal (double precision, " + a->ideal + ", from " + a->original + ")";
      char buf[160];
      std::snprintf(buf, sizeof buf, "load %.1f ms, render %.1f ms", ms(t2 - t1), ms(t3 - t2));
      timing = buf;
    } else if (a->renderer == "reference") {
      // The driver's whole arithmetic, its S3TC decoder included, so the image equals that driver's.
      reference::RenderOptions ro;
      ro.model = reference_model_for(a->gl, a->reference_model);
      reference::check_renders(ro.model, width, height);
      const reference::FrameVolume volume =
          reference::frame_volume_group(h.format, h.extent, payload, channel, ro.model.decode);
      const auto t2 = clock::now();
      ro.range = a->range == "embree" ? reference::SliceRangeMethod::Embree
                 : a->range == "all"  ? reference::SliceRangeMethod::All
                                      : reference::SliceRangeMethod::Analytic;
      rgba = reference::render_frame(scene, volume, ro);
      const auto t3 = clock::now();
      device = "reference (CPU, driver model " + std::string(ro.model.name) + ", texels decoded under profile " +
               std::string(to_string(ro.model.decode)) + ")";
      char buf[160];
      std::snprintf(buf, sizeof buf, "load %.1f ms, decode %.1f ms, render %.1f ms", ms(t1 - t0), ms(t2 - t1),
                    ms(t3 - t2));
      timing = buf;
    } else {
      gpu::GlContext ctx(context_options(a->gl));
      if (a->texture == "vtc" && h.format == Format::Raw)
        throw UsageError("--texture vtc is for PVTC/E-PVTC files; " + a->input + " is raw");
      gpu::GroupTexture texture(ctx, h.format, h.extent,
                                a->texture == "vtc" ? Layout::VtcBricks : Layout::BlockArray);
      gpu::SliceRenderer renderer(ctx, scene);
      const auto t2 = clock::now();
      texture.upload(payload);
      glFinish();  // stage times cross the GPU (SPEC §10)
      const auto t3 = clock::now();
      rgba = renderer.render(texture, channel);
      const auto t4 = clock::now();
      device = ctx.info().renderer;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "load %.1f ms, upload %.1f ms, render %.1f ms (first frame: shader compilation and readback "
                    "included)",
                    ms(t1 - t0), ms(t3 - t2), ms(t4 - t3));
      timing = buf;
    }

    compare::Image image(int(width), int(height), 4, compare::SampleType::u8);
    for (uint32_t y = 0; y < height; ++y)  // GL's row 0 is the bottom one
      for (uint32_t x = 0; x < width; ++x)
        for (int c = 0; c < 4; ++c)
          image.at(int(x), int(height - 1 - y), c) = float(rgba[(size_t(y) * width + x) * 4 + c]);
    compare::write_image(a->output, image);
    std::fprintf(stderr, "%s: step %u, %s, %s\n  %s\n", a->output.c_str(), a->scene.step, scene.to_string().c_str(),
                 device.c_str(), timing.c_str());
    return int(kOk);
  };
}

PVTC_COMMAND(render, "render", "Render one step of a container file (OpenGL slice renderer or CPU reference)", setup);

}  // namespace
}  // namespace pvtc::cli
