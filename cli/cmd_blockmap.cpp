// pvtc blockmap: where a codec artefact is. Per-block voxel error of one slice of one step as a heat map
// (compare/error_maps.h colour bands) and the worst blocks, each with the `pvtc block` command that shows it.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "compare/image_io.h"
#include "conform/block_map.h"
#include "container/container.h"
#include "io/animation_stream.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, original, output = "blockmap.png", profile, metric = "max";
  uint32_t step = 0;
  int slice = -1;
  size_t worst = 10;
  bool json = false;
};

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("FILE", a->input, "Container file")->required()->check(CLI::ExistingFile);
  app.add_option("--original", a->original, "The animation the file was encoded from")
      ->required()
      ->check(CLI::ExistingPath);
  app.add_option("--step", a->step, "Animation step")->capture_default_str();
  app.add_option("--slice", a->slice, "Slice z (-1: the slice holding the worst block)")->capture_default_str();
  app.add_option("-o,--output", a->output, "Heat-map image, one pixel per voxel (written atomically)")
      ->capture_default_str();
  app.add_option("--metric", a->metric, "Block colour by: max (|error|) or rmse")
      ->capture_default_str()
      ->check(CLI::IsMember({"max", "rmse"}));
  app.add_option("--worst", a->worst, "Worst blocks to list")->capture_default_str();
  app.add_option("--profile", a->profile, "Decode profile (default: the one the file was encoded for)");
  app.add_flag("--json", a->json, "Print JSON instead of text");
  return [a] {
    const ContainerReader reader = ContainerReader::open(a->input);
    const ContainerHeader& h = reader.header();
    if (a->step >= h.steps)
      throw UsageError("--step " + std::to_string(a->step) + ": " + a->input + " has " + std::to_string(h.steps) +
                       " steps");
    if (a->slice >= int(h.extent.z))
      throw UsageError("--slice " + std::to_string(a->slice) + ": the volume has " + std::to_string(h.extent.z) +
                       " slices");
    DecodeOptions opt;
    opt.profile = h.encoding.profile;
    opt.ccc = h.encoding.ccc;
    if (!a->profile.empty()) opt.profile = profile(a->profile);
    // Streamed (io/animation_stream.h): only the step mapped is held, not the original animation.
    io::AnimationStream original = io::AnimationStream::open(a->original, {});
    if (original.extent() != h.extent || original.step_count() != h.steps)
      throw UsageError(a->original + " (" + original.extent().to_string() + ", " +
                       std::to_string(original.step_count()) + " steps) does not match " + a->input + " (" +
                       h.extent.to_string() + ", " + std::to_string(h.steps) + " steps)");
    const uint32_t group = group_of_step(h.format, a->step);
    const auto decoded = decode_group(h.format, h.extent, reader.load_group(group).bytes(), opt);
    const auto& step = decoded[channel_of_step(h.format, a->step)];
    const std::vector<uint8_t> original_step = original.step(a->step);
    const std::span<const uint8_t> orig = original_step;
    const uint32_t z = a->slice >= 0 ? uint32_t(a->slice) : conform::worst_slice(h.extent, orig, step);
    const conform::SliceBlockMap m = conform::slice_block_map(h.extent, orig, step, z);
    const auto metric = a->metric == "max" ? compare::BlockMetric::max : compare::BlockMetric::rmse;
    compare::write_image(a->output, compare::block_map(m.errors, int(h.extent.x), int(h.extent.y), metric));
    const auto worst = compare::worst_blocks(m.errors, a->worst);
    const auto command = [&](const compare::BlockRank& r) -> std::string {
      if (h.format == Format::Raw) return "";  // raw voxels have no blocks to inspect
      return "pvtc block " + a->input + " --group " + std::to_string(group) + " --block " + std::to_string(r.bx) + "," +
             std::to_string(r.by) + "," + std::to_string(z) + " --profile " + std::string(to_string(opt.profile)) +
             " --original " + a->original;
    };
    double max_all = 0;
    for (double v : m.errors.max) max_all = std::max(max_all, v);
    if (a->json) {
      nlohmann::ordered_json j;
      j["file"] = a->input;
      j["step"] = a->step;
      j["group"] = group;
      j["slice"] = z;
      j["profile"] = std::string(to_string(opt.profile));
      j["image"] = a->output;
      j["blocks"] = {m.errors.blocks_x, m.errors.blocks_y};
      j["max_abs_error"] = max_all;
      auto list = nlohmann::ordered_json::array();
      for (const auto& r : worst)
        list.push_back({{"bx", r.bx},
                        {"by", r.by},
                        {"z", z},
                        {"max_abs_error", r.max},
                        {"rmse", r.rmse},
                        {"command", command(r)}});
      j["worst"] = list;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s: step %u (group %u), slice %u, %dx%d blocks, profile %s, max |error| %g\n", a->output.c_str(),
                  a->step, group, z, m.errors.blocks_x, m.errors.blocks_y, to_string(opt.profile).data(), max_all);
      std::printf("worst blocks (bx,by: max |error|, RMSE):\n");
      for (const auto& r : worst)
        std::printf("  %3d,%-3d %4g  %7.3f   %s\n", r.bx, r.by, r.max, r.rmse, command(r).c_str());
      if (worst.empty()) std::printf("  none: the slice decodes exactly\n");
    }
    return int(kOk);
  };
}

PVTC_COMMAND(blockmap, "blockmap", "Per-block error heat map of one slice and the worst blocks", setup);

}  // namespace
}  // namespace pvtc::cli
