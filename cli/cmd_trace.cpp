// pvtc trace: the samples along one pixel's ray in the CPU reference renderer (SPEC §8), under the driver
// model `pvtc render --renderer reference` draws (llvmpipe's, softpipe's with its defects, ...): where each
// sampled, the taps and weights of its filter, the texels a defect made it read instead, the block it read,
// the value and transfer-function entry it produced, the colour after blending it, and, given the original
// data, the error each sample adds to the pixel.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/gl_options.h"
#include "cli/scene_options.h"
#include "container/container.h"
#include "io/load.h"
#include "reference/renderer.h"
#include "reference/trace.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, pixel, original, reference_model;
  bool json = false, without_defects = false;
  SceneOptions scene;
  GlOptions gl;
};

// A weight of the second tap as the filter holds it: 8-bit units for the fixed-point filter, the fp32
// fraction for a float one.
nlohmann::json weight_json(float w, bool fixed8) {
  if (fixed8) return uint32_t(w * 256.0f);
  return double(w);
}

std::pair<uint32_t, uint32_t> parse_pixel(const std::string& s) {
  unsigned x = 0, y = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%u,%u%c", &x, &y, &extra) != 2)
    throw UsageError("--pixel must be X,Y, e.g. 256,256 (got '" + s + "')");
  return {x, y};
}

std::string rgba(const reference::Texel& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%3u %3u %3u %3u", t[0], t[1], t[2], t[3]);
  return buf;
}

nlohmann::json to_json(const reference::PixelTrace& t, uint32_t x, uint32_t y, const reference::Scene& scene,
                       Format format, bool fixed8) {
  nlohmann::json j;
  j["pixel"] = {x, y};
  j["model"] = t.model;
  j["weights_unit"] = fixed8 ? "1/256" : "1";
  j["framebuffer_pixel"] = {t.px, t.py};
  j["format"] = std::string(to_string(format));
  j["scene"] = scene.to_string();
  j["final"] = t.final_colour;
  if (t.has_original) j["original_final"] = t.original_colour;
  j["samples"] = nlohmann::json::array();
  for (const auto& s : t.samples) {
    nlohmann::json e;
    e["slice"] = s.slice;
    e["v"] = s.v;
    e["taps"] = s.taps;
    e["weights"] = {weight_json(s.weights[0], fixed8), weight_json(s.weights[1], fixed8),
                    weight_json(s.weights[2], fixed8)};
    if (s.defect) e["reads"] = s.reads;  // the texels the taps read instead (a defect of the model)
    e["block"] = s.block;
    e["value"] = double(s.value) * 255.0;
    e["tf"] = s.tf;
    e["dst"] = s.dst;
    if (t.has_original) {
      e["original_value"] = double(s.original_value) * 255.0;
      e["value_error"] = (double(s.value) - double(s.original_value)) * 255.0;
      e["original_tf"] = s.original_tf;
      e["contribution"] = s.contribution;
    }
    j["samples"].push_back(e);
  }
  return j;
}

std::string weight_text(float w, bool fixed8) {
  char buf[24];
  if (fixed8)
    std::snprintf(buf, sizeof buf, "%u", uint32_t(w * 256.0f));
  else
    std::snprintf(buf, sizeof buf, "%.4f", double(w));
  return buf;
}

void print_text(const reference::PixelTrace& t, uint32_t x, uint32_t y, const reference::Scene& scene, Format format,
                bool fixed8) {
  std::printf("pixel %u,%u (framebuffer %u,%u), %s, %s, driver model %s\n", x, y, t.px, t.py,
              std::string(to_string(format)).c_str(), scene.to_string().c_str(), t.model.c_str());
  std::printf("%5s  %-26s %-13s %-28s %7s  %-15s  %-15s", "slice", "v (x, y, z)", "block",
              fixed8 ? "taps x,y,layer (w/256)" : "taps x,y,z (w)", "value", "tf RGBA", "dst RGBA");
  if (t.has_original) std::printf("  %7s %7s  %-19s", "orig", "error", "contribution RGBA");
  std::printf("\n");
  for (const auto& s : t.samples) {
    char v[64], block[32], taps[96];
    std::snprintf(v, sizeof v, "%.6f %.6f %.6f", s.v[0], s.v[1], s.v[2]);
    std::snprintf(block, sizeof block, "%d,%d,%d", s.block[0], s.block[1], s.block[2]);
    std::snprintf(taps, sizeof taps, "%d-%d(%s) %d-%d(%s) %d-%d(%s)", s.taps[0][0], s.taps[1][0],
                  weight_text(s.weights[0], fixed8).c_str(), s.taps[0][1], s.taps[2][1],
                  weight_text(s.weights[1], fixed8).c_str(), s.taps[0][2], s.taps[4][2],
                  weight_text(s.weights[2], fixed8).c_str());
    std::printf("%5u  %-26s %-13s %-28s %7.3f  %-15s  %-15s", s.slice, v, block, taps, double(s.value) * 255.0,
                rgba(s.tf).c_str(), rgba(s.dst).c_str());
    if (t.has_original)
      std::printf("  %7.3f %+7.3f  %+4d %+4d %+4d %+4d", double(s.original_value) * 255.0,
                  (double(s.value) - double(s.original_value)) * 255.0, s.contribution[0], s.contribution[1],
                  s.contribution[2], s.contribution[3]);
    std::printf("\n");
    if (s.defect)  // the defect's taps: which texel each moved tap read instead
      for (size_t i = 0; i < 8; ++i)
        if (s.reads[i] != s.taps[i])
          std::printf("%5s  defect: tap (%d, %d, %d) read texel (%d, %d, %d)\n", "", s.taps[i][0], s.taps[i][1],
                      s.taps[i][2], s.reads[i][0], s.reads[i][1], s.reads[i][2]);
  }
  std::printf("%zu samples inside the volume; final colour %s", t.samples.size(), rgba(t.final_colour).c_str());
  if (t.has_original) {
    std::printf("; from the original %s; difference", rgba(t.original_colour).c_str());
    for (int c = 0; c < 4; ++c) std::printf(" %+d", int(t.final_colour[c]) - int(t.original_colour[c]));
  }
  std::printf("\n");
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("FILE", a->input, "Container file (pvtc encode/import)")->required()->check(CLI::ExistingFile);
  app.add_option("--pixel", a->pixel, "Pixel X,Y of the image pvtc render writes (0,0: top left)")->required();
  app.add_option("--original", a->original,
                 "The original (uncompressed) data the container was made from: adds each sample's error, from "
                 "the original's 8-bit voxels (as pvtc encode loads them) filtered as raw")
      ->check(CLI::ExistingPath);
  app.add_flag("--json", a->json, "Print JSON instead of a table");
  add_scene_options(app, a->scene);
  add_gl_options(app, a->gl);
  app.add_option("--reference-model", a->reference_model,
                 "The driver model traced (" + reference::driver_model_names() +
                     "; default: the --driver's, llvmpipe for auto), with its known defects: the pixel pvtc render "
                     "--renderer reference draws with the same options");
  app.add_flag("--without-defects", a->without_defects, "Leave the model's known defects out");
  return [a] {
    const auto [x, y] = parse_pixel(a->pixel);
    const ContainerReader reader = ContainerReader::open(a->input);
    const ContainerHeader& h = reader.header();
    const reference::Scene scene = make_scene(a->scene, h, a->input);
    if (x >= scene.width || y >= scene.height)
      throw UsageError("--pixel " + a->pixel + " is outside the " + std::to_string(scene.width) + "x" +
                       std::to_string(scene.height) + " viewport");
    std::vector<uint8_t> original;
    if (!a->original.empty()) {
      // The 8-bit voxels pvtc encode made the container from (io::load_animation, as pvtc block loads them).
      Animation orig = io::load_animation(a->original);
      if (orig.extent != h.extent)
        throw FileError(a->original, "is " + orig.extent.to_string() + ", " + a->input + " is " + h.extent.to_string());
      if (a->scene.step >= orig.step_count())
        throw FileError(a->original, "has " + std::to_string(orig.step_count()) + " steps, --step is " +
                                         std::to_string(a->scene.step));
      original = std::move(orig.steps[a->scene.step]);
    }
    reference::DriverModel model = request::reference_model(a->reference_model, a->gl.driver);
    if (a->without_defects) model = model.without_defects();
    reference::check_renders(model, scene.width, scene.height);
    const bool fixed8 = model.filter == reference::FilterModel::Fixed8;
    const GroupBytes payload = reader.load_group(group_of_step(h.format, a->scene.step));
    // The texels the driver samples, as pvtc render --renderer reference decodes them.
    const reference::FrameVolume volume = reference::frame_volume_group(
        h.format, h.extent, payload.bytes(), channel_of_step(h.format, a->scene.step), model.decode_for(h.format));
    // The image's row 0 is the top one, GL's the bottom one.
    const reference::PixelTrace t = reference::trace_pixel(scene, volume, x, scene.height - 1 - y, original, model);
    if (a->json)
      std::printf("%s\n", to_json(t, x, y, scene, h.format, fixed8).dump(2).c_str());
    else
      print_text(t, x, y, scene, h.format, fixed8);
    return int(kOk);
  };
}

PVTC_COMMAND(trace, "trace", "List the samples along one pixel's ray in the CPU reference renderer", setup);

}  // namespace
}  // namespace pvtc::cli
