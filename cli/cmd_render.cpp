// pvtc render: one step of a container file through the GL slice renderer (SPEC §6) or the CPU reference
// renderer (SPEC §8, bit-exact with GL on llvmpipe) into an RGBA8 image. Both take the same Scene.
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/gl/module.h"
#include "cli/gl_options.h"
#include "cli/laps.h"
#include "cli/scene_options.h"
#include "compare/image_io.h"
#include "container/container.h"
#include "io/load.h"
#include "reference/ideal_renderer.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

enum class Renderer : uint8_t { Gl, Reference, Ideal };

// The options' words and what they mean: the words are checked by CLI11 and turned into enums once, before
// the command runs; the code below compares enums, never the words.
const std::map<std::string, Renderer> kRenderers{
    {"gl", Renderer::Gl}, {"reference", Renderer::Reference}, {"ideal", Renderer::Ideal}};
enum class Texture : uint8_t { Array, Vtc };
const std::map<std::string, Texture> kTextures{{"array", Texture::Array}, {"vtc", Texture::Vtc}};
const std::map<std::string, reference::SliceRangeMethod> kSliceRanges{
    {"analytic", reference::SliceRangeMethod::Analytic},
    {"embree", reference::SliceRangeMethod::Embree},
    {"all", reference::SliceRangeMethod::All}};
const std::map<std::string, reference::IdealIntegration> kIntegrations{
    {"slices", reference::IdealIntegration::Slices}, {"march", reference::IdealIntegration::RayMarch}};

struct Args {
  std::string input, output = "render.png";
  std::string renderer_word = "gl", range_word = "analytic", ideal_word = "slices", texture_word = "array",
              loop_word = "best";
  Renderer renderer = Renderer::Gl;
  SceneOptions scene;
  GlOptions gl;
  reference::SliceRangeMethod range = reference::SliceRangeMethod::Analytic;
  reference::PixelLoop loop = reference::PixelLoop::Best;
  reference::IdealIntegration ideal = reference::IdealIntegration::Slices;
  Texture texture = Texture::Array;
  std::string original, reference_model;
  bool without_defects = false;
  double march_step = 0.25;
};

using Frame = RenderedFrame;

// The group payload of the scene's step, mapped from the file where it can be: the "load" stage of every
// renderer.
GroupBytes load_group(const Args& a, const ContainerReader& reader) {
  return reader.load_group(group_of_step(reader.header().format, a.scene.step));
}

Frame render_ideal(const Args& a, const ContainerReader& reader, const reference::Scene& scene) {
  const ContainerHeader& h = reader.header();
  load_group(a, reader);  // read (and checksum-verified) as before, though the ideal renderer draws the original
  Laps laps;
  if (a.original.empty()) throw UsageError("--renderer ideal needs --original FILE (the uncompressed data)");
  const FloatAnimation orig = io::load_float(a.original);
  if (orig.extent != h.extent)
    throw FileError(a.original, "is " + orig.extent.to_string() + ", " + a.input + " is " + h.extent.to_string());
  if (a.scene.step >= orig.step_count())
    throw FileError(a.original,
                    "has " + std::to_string(orig.step_count()) + " steps, --step is " + std::to_string(a.scene.step));
  Frame f;
  f.stages.emplace_back("load", laps.lap());
  reference::IdealOptions io;
  io.integration = a.ideal;
  io.march_step = a.march_step;
  f.rgba = reference::to_rgba8(reference::render_ideal(scene, reference::resolve_transfer_function(a.scene.tf),
                                                       orig.steps[a.scene.step], h.range, io));
  f.stages.emplace_back("render", laps.lap());
  f.device = "ideal (double precision, " + a.ideal_word + ", from " + a.original + ")";
  return f;
}

Frame render_reference(const Args& a, const ContainerReader& reader, const reference::Scene& scene) {
  const ContainerHeader& h = reader.header();
  Laps laps;
  const GroupBytes payload = load_group(a, reader);
  Frame f;
  f.stages.emplace_back("load", laps.lap());
  // The driver's whole arithmetic, its S3TC decoder included, so the image equals that driver's.
  reference::RenderOptions ro;
  ro.model = reference_model_for(a.gl, a.reference_model);
  if (a.without_defects) ro.model = ro.model.without_defects();
  reference::check_renders(ro.model, scene.width, scene.height);
  ro.range = a.range;
  ro.loop = a.loop;
  reference::RenderTimings t;
  reference::RenderStats stats;
  ro.timings = &t;
  ro.stats = &stats;
  // Decoded on demand: only the blocks that samples outside the empty bricks read (docs/reference.md).
  const reference::FrameGroup group{h.format, h.extent, payload.bytes(), channel_of_step(h.format, a.scene.step)};
  f.rgba = reference::render_frame(scene, group, ro);
  f.stages.emplace_back("empty space", t.empty_space_ms);
  f.stages.emplace_back("decode", t.decode_ms);
  f.stages.emplace_back("render", t.render_ms);
  if (stats.blocks > 0)
    f.note = "; " + std::to_string(stats.blocks_decoded) + " of " + std::to_string(stats.blocks) + " blocks decoded";
  f.device = "reference (CPU, driver model " + ro.model.describe() + ", texels decoded under profile " +
             std::string(to_string(ro.model.decode)) + ")";
  return f;
}

Frame render_gl(const Args& a, const ContainerReader& reader, const reference::Scene& scene) {
  const ContainerHeader& h = reader.header();
  if (a.texture == Texture::Vtc && h.format == Format::Raw)
    throw UsageError("--texture vtc is for PVTC/E-PVTC files; " + a.input + " is raw");
  const GlModule& gl = gl_module("pvtc render --renderer gl");
  Laps laps;
  const GroupBytes payload = load_group(a, reader);
  const double load_ms = laps.lap();
  GlFrameRequest request;
  request.scene = &scene;
  request.format = h.format;
  request.extent = h.extent;
  request.payload = payload.bytes();
  request.channel = channel_of_step(h.format, a.scene.step);
  request.context = context_options(a.gl);
  request.vtc = a.texture == Texture::Vtc;
  Frame f = gl.render(request);
  f.stages.insert(f.stages.begin(), {"load", load_ms});
  return f;
}

// Writes the frame as an image (top row first) and prints what was drawn, by what, and the stage times
// (the write's included).
void write_frame(const Args& a, const reference::Scene& scene, Frame f) {
  Laps laps;
  const uint32_t width = scene.width, height = scene.height;
  compare::write_gl_rgba8(a.output, f.rgba, int(width), int(height));
  f.stages.emplace_back("write", laps.lap());
  std::string timing;
  for (const auto& [name, ms] : f.stages) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s %.1f ms", timing.empty() ? "" : ", ", name, ms);
    timing += buf;
  }
  std::fprintf(stderr, "%s: step %u, %s, %s\n  %s%s\n", a.output.c_str(), a.scene.step, scene.to_string().c_str(),
               f.device.c_str(), timing.c_str(), f.note.c_str());
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("FILE", a->input, "Container file (pvtc encode/import)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", a->output, "Output image (PNG, EXR, ...; written atomically)")->capture_default_str();
  app.add_option("--renderer", a->renderer_word,
                 "Renderer: gl (the OpenGL slice renderer), reference (the CPU renderer; equals gl on llvmpipe) or "
                 "ideal (double precision from --original, no quantisation)")
      ->capture_default_str()
      ->check(CLI::IsMember(kRenderers));
  add_scene_options(app, a->scene);
  add_gl_options(app, a->gl);
  app.add_option("--texture", a->texture_word,
                 "gl, PVTC/E-PVTC: array (GL_TEXTURE_2D_ARRAY, every driver; bit-exact with the reference on "
                 "llvmpipe) or vtc (GL_TEXTURE_3D in NV_texture_compression_vtc's brick order, where exposed)")
      ->capture_default_str()
      ->check(CLI::IsMember(kTextures));
  app.add_option("--reference-model", a->reference_model,
                 "reference: the driver model whose arithmetic it follows (" + reference::driver_model_names() +
                     "; default: the --driver's, llvmpipe for auto), with its known defects "
                     "(docs/driver-models.md): the frame that driver draws");
  app.add_flag("--without-defects", a->without_defects,
               "reference: leave the model's known defects out: the frame the driver should have drawn");
  app.add_option("--slice-range", a->range_word,
                 "reference: how each pixel finds its slices: analytic, embree or all (the same image; speed only)")
      ->capture_default_str()
      ->check(CLI::IsMember(kSliceRanges));
  app.add_option("--pixel-loop", a->loop_word,
                 "reference: the pixel loop: best (avx2 where the CPU has it, else sse2), scalar (the model, a "
                 "pixel at a time), sse2 or avx2 (eight pixels at a time; the same image, speed only)")
      ->capture_default_str()
      ->check(CLI::IsMember(reference::pixel_loop_names()));
  app.add_option("--original", a->original,
                 "ideal: the original (uncompressed, e.g. float NRRD) data the container was made from")
      ->check(CLI::ExistingPath);
  app.add_option("--ideal", a->ideal_word, "ideal: slices (the scene's slices, in double) or march (ray marching)")
      ->capture_default_str()
      ->check(CLI::IsMember(kIntegrations));
  app.add_option("--march-step", a->march_step, "ideal march: step in voxel spacings")->capture_default_str();
  return [a] {
    a->renderer = kRenderers.at(a->renderer_word);
    a->texture = kTextures.at(a->texture_word);
    a->range = kSliceRanges.at(a->range_word);
    a->loop = *reference::parse_pixel_loop(a->loop_word);
    a->ideal = kIntegrations.at(a->ideal_word);
    if (a->without_defects && a->renderer != Renderer::Reference)
      throw UsageError("--without-defects applies to --renderer reference only (the driver draws its defects)");
    if (a->texture == Texture::Vtc && a->renderer != Renderer::Gl)
      throw UsageError("--texture vtc applies to --renderer gl only (the reference models the 2D-array path)");
    compare::check_image_output(a->output);  // before the render, not after it
    Laps laps;
    const ContainerReader reader = ContainerReader::open(a->input);
    const reference::Scene scene = make_scene(a->scene, reader.header(), a->input);
    const double scene_ms = laps.lap();
    Frame frame = a->renderer == Renderer::Ideal       ? render_ideal(*a, reader, scene)
                  : a->renderer == Renderer::Reference ? render_reference(*a, reader, scene)
                                                       : render_gl(*a, reader, scene);
    frame.stages.insert(frame.stages.begin(), {"open", scene_ms});
    write_frame(*a, scene, std::move(frame));  // a copy of the image would fault in 64 fresh pages at 256x256
    return int(kOk);
  };
}

PVTC_COMMAND(render, "render", "Render one step of a container file (OpenGL slice renderer or CPU reference)", setup);

}  // namespace
}  // namespace pvtc::cli
