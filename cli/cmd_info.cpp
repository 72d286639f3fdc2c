// pvtc info: a container's header, its groups' stored and decoded sizes, and the compression ratios.
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "codec/astc_footprints.h"
#include "codec/format.h"
#include "codec/profile.h"
#include "container/container.h"
#include "container/json_report.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string file;
  bool json = false;
};

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

int run(const Args& a) {
  ContainerReader r = ContainerReader::open(a.file);
  const ContainerHeader& h = r.header();
  uint64_t stored = 0, decoded = 0;
  for (uint32_t g = 0; g < r.group_count(); ++g) stored += r.entry(g).stored_size, decoded += r.entry(g).decoded_size;
  // Against the animation as 8-bit voxels (SPEC §1), what a player would otherwise read.
  double voxels = double(h.extent.voxels()) * h.steps;

  if (a.json) {
    std::printf("%s\n", info_json(r, a.file).c_str());
    return kOk;
  }

  auto s = [](auto v) { return std::string(to_string(v)); };
  std::printf("file        %s (%llu bytes)\n", a.file.c_str(), (unsigned long long)r.file_size());
  std::printf("format      %s, layout %s, stage 1 %s\n", s(h.format).c_str(), s(h.layout).c_str(), s(h.stage1).c_str());
  if (is_astc(h.format))  // only for ASTC: the other formats' reports keep their bytes
    std::printf("blocks      ASTC %s, %u steps per group (in %s)\n",
                footprint_name(format_info(h.format).block).c_str(), format_info(h.format).steps_per_group,
                format_info(h.format).steps_per_group == 3 ? "R, G, B; A = 255" : "R, G, B, A");
  std::printf("extent      %s, spacing %g x %g x %g\n", h.extent.to_string().c_str(), h.spacing.x, h.spacing.y,
              h.spacing.z);
  std::printf("steps       %u in %u groups\n", h.steps, r.group_count());
  std::printf("range       %g .. %g (originally %s)\n", h.range.min, h.range.max, s(h.range.source_type).c_str());
  std::printf("encoding    quality %s, profile %s, ccc %s, even precision %s\n", s(h.encoding.quality).c_str(),
              s(h.encoding.profile).c_str(), s(h.encoding.ccc).c_str(), h.encoding.even_precision ? "on" : "off");
  std::printf("\n%7s %-9s %12s %12s %8s\n", "group", "steps", "stored", "decoded", "ratio");
  const uint32_t per_group = format_info(h.format).steps_per_group;
  for (uint32_t g = 0; g < r.group_count(); ++g) {
    const GroupEntry& e = r.entry(g);
    uint32_t first = group_step(h.format, g, 0, h.steps), last = group_step(h.format, g, per_group - 1, h.steps);
    std::string steps = first == last ? std::to_string(first) : std::to_string(first) + "-" + std::to_string(last);
    std::printf("%7u %-9s %12llu %12llu %7.3f:1\n", g, steps.c_str(), (unsigned long long)e.stored_size,
                (unsigned long long)e.decoded_size, ratio(double(e.decoded_size), double(e.stored_size)));
  }
  std::printf("%7s %-9s %12llu %12llu %7.3f:1  (stage 1)\n", "total", "", (unsigned long long)stored,
              (unsigned long long)decoded, ratio(double(decoded), double(stored)));
  std::printf("overall     %.3f:1 (%.0f bytes of 8-bit voxels in a %llu-byte file)\n",
              ratio(voxels, double(r.file_size())), voxels, (unsigned long long)r.file_size());
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("file", a->file, "Container file")->required();
  app.add_flag("--json", a->json, "Print the report as JSON");
  return [a] { return run(*a); };
}

PVTC_COMMAND(info, "info", "Show a container's header, groups and compression ratios", setup);

}  // namespace
}  // namespace pvtc::cli
