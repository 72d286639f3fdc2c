// pvtc linearity: how far filter-then-correct and correct-then-filter of the E-PVTC correction differ
// (SPEC §4, eq. 4.7) over every sample of one frame, under the 8-bit model and under float filtering, and
// what that does to the final image.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/scene_options.h"
#include "codec/block_decode.h"
#include "container/container.h"
#include "reference/linearity.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input;
  SceneOptions scene;  // no --layers or --region: fixed8 layers, the whole view
  bool json = false;
  Args() { scene.size = "256x256"; }
};

nlohmann::json to_json(const reference::DifferenceStats& s) {
  nlohmann::json bins = nlohmann::json::array();
  const auto& e = reference::DifferenceStats::kEdges;
  for (size_t i = 0; i < s.bins.size(); ++i) {
    const std::string label = i == 0             ? "0"
                              : i < std::size(e) ? "<=" + nlohmann::json(e[i]).dump()
                                                 : ">" + nlohmann::json(e[std::size(e) - 1]).dump();
    bins.push_back({{"lsb", label}, {"samples", s.bins[i]}});
  }
  return {{"samples", s.samples}, {"max_lsb", s.max}, {"mean_lsb", s.mean()}, {"distribution", bins}};
}

void print(const char* name, const reference::DifferenceStats& s) {
  std::printf("%s: %llu samples, max %.4f LSB, mean %.4f LSB\n", name, (unsigned long long)s.samples, s.max, s.mean());
  const auto& e = reference::DifferenceStats::kEdges;
  for (size_t i = 0; i < s.bins.size(); ++i) {
    char label[32];
    if (i == 0)
      std::snprintf(label, sizeof label, "= 0");
    else if (i < std::size(e))
      std::snprintf(label, sizeof label, "(%g, %g]", e[i - 1], e[i]);
    else
      std::snprintf(label, sizeof label, "> %g", e[std::size(e) - 1]);
    std::printf("  %-12s %12llu  %6.2f%%\n", label, (unsigned long long)s.bins[i],
                s.samples ? 100.0 * double(s.bins[i]) / double(s.samples) : 0.0);
  }
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("FILE", a->input, "E-PVTC container file")->required()->check(CLI::ExistingFile);
  SceneOptions& o = a->scene;
  app.add_option("--step", o.step, "Animation step")->capture_default_str();
  app.add_option("--rotate", o.rotation, "View rotation about X, Y, Z in degrees")->expected(3)->capture_default_str();
  app.add_option("--scale", o.scale, "Orthographic zoom")->capture_default_str();
  app.add_option("--size", o.size, "Viewport WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--slices", o.slices, "View-aligned slices (0: the volume's diagonal in voxels)")
      ->capture_default_str();
  app.add_option("--tf", o.tf, "Transfer function preset or JSON file (for the image comparison)")
      ->capture_default_str();
  app.add_option("--ccc", o.ccc, "Correction formula: exact or thesis (default: the file's)")
      ->check(CLI::IsMember(name_list(kCccNames)));
  app.add_flag("--json", a->json, "Print the report as JSON");
  return [a] {
    const ContainerReader reader = ContainerReader::open(a->input);
    const ContainerHeader& h = reader.header();
    if (h.format != Format::EPVTC)
      throw UsageError(a->input + " is " + std::string(to_string(h.format)) + "; linearity needs an E-PVTC file");
    const reference::Scene scene = make_scene(a->scene, h, a->input);
    const GroupBytes payload = reader.load_group(group_of_step(h.format, a->scene.step));
    const auto texels = decode_group_texels(h.format, h.extent, payload.bytes(), DecodeProfile::Llvmpipe);
    const auto r = reference::measure_linearity(scene, h.extent, texels, channel_of_step(h.format, a->scene.step));
    if (a->json) {
      nlohmann::json j{
          {"file", a->input},
          {"scene", scene.to_string()},
          {"fixed8", to_json(r.fixed8)},
          {"float", to_json(r.float_model)},
          {"image",
           {{"pixels", r.pixels}, {"differing_pixels", r.differing_pixels}, {"max_channel_diff", r.max_channel_diff}}}};
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf(
          "%s: %s\n|filter-then-correct - correct-then-filter| per sample (texels decoded under profile llvmpipe)\n",
          a->input.c_str(), scene.to_string().c_str());
      print("8-bit fixed-point filter", r.fixed8);
      print("float filter", r.float_model);
      std::printf("final image (filter then correct vs correct then filter): %llu of %llu pixels differ, max %d LSB\n",
                  (unsigned long long)r.differing_pixels, (unsigned long long)r.pixels, r.max_channel_diff);
    }
    return int(kOk);
  };
}

PVTC_COMMAND(linearity, "linearity", "Measure filter-then-correct vs correct-then-filter of the E-PVTC CCC (eq. 4.7)",
             setup);

}  // namespace
}  // namespace pvtc::cli
