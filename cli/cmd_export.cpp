// pvtc export: one group's exact payload bytes as a DDS file (KTX 1 for ASTC), for standard texture tools
// (SPEC §5).
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "container/container.h"
#include "container/dds.h"
#include "container/ktx.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string file, output;
  uint32_t group = 0;
  bool dx10 = false;
};

int run(const Args& a) {
  ContainerReader r = ContainerReader::open(a.file);
  const ContainerHeader& h = r.header();
  if (a.group >= r.group_count())
    throw UsageError("--group " + std::to_string(a.group) + " is out of range: " + a.file + " has groups 0-" +
                     std::to_string(r.group_count() - 1));
  if (h.layout == Layout::VtcBricks)
    throw UnsupportedError(a.file + " holds the VTC brick layout, which DDS files cannot describe");
  const GroupBytes group = r.load_group(a.group);
  const std::span<const uint8_t> payload = group.bytes();
  if (is_astc(h.format)) {
    if (a.dx10) throw UsageError("--dx10 is a DDS header; " + a.file + " holds ASTC, which is exported as KTX 1");
    write_ktx(a.output, h.format, h.extent, payload);
    std::printf("%s: %s of %s, KTX %s %s, %zu payload bytes\n", a.output.c_str(), describe_group(h, a.group).c_str(),
                a.file.c_str(), format_info(h.format).block.z > 1 ? "3D texture" : "2D array of",
                h.extent.to_string().c_str(), payload.size());
    return kOk;
  }
  write_dds(a.output, h.format, h.extent, payload, {.dx10 = a.dx10});
  std::printf("%s: %s of %s, %s %s, %zu payload bytes\n", a.output.c_str(), describe_group(h, a.group).c_str(),
              a.file.c_str(), a.dx10 ? "DX10 2D array of" : "volume", h.extent.to_string().c_str(), payload.size());
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("file", a->file, "Container file")->required();
  app.add_option("-g,--group", a->group,
                 "Group to export (group g holds steps 3g..3g+2 for PVTC/E-PVTC, ng..ng+n-1 for astc of n steps)")
      ->capture_default_str();
  app.add_flag("--dx10", a->dx10,
               "Write the DX10 header as a 2D texture array of Z layers (default: a legacy-header volume texture, "
               "which OpenImageIO reads)");
  app.add_option("-o,--output", a->output, "Output DDS file (KTX 1 for an astc container)")->required();
  return [a] { return run(*a); };
}

PVTC_COMMAND(export_dds, "export", "Export one group's payload as a DDS texture (KTX for ASTC)", setup);

}  // namespace
}  // namespace pvtc::cli
