// pvtc formats: the format and decode-profile tables, as the code uses them.
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "codec/format.h"
#include "codec/profile.h"

namespace pvtc::cli {
namespace {

std::function<int()> setup(CLI::App& app) {
  return [] {
    std::printf("formats:\n");
    for (const auto& f : kFormats)
      std::printf("  %-6s %-4s %u steps/group, %2u-byte %ux%u blocks  %.*s\n", f.name.data(), f.block_codec.data(),
                  f.steps_per_group, f.block_bytes, f.block_width, f.block_width, int(f.description.size()),
                  f.description.data());
    std::printf("decode profiles:\n");
    for (const auto& p : kProfiles)
      std::printf("  %-9.*s %.*s\n", int(p.name.size()), p.name.data(), int(p.source.size()), p.source.data());
    return int(kOk);
  };
}

PVTC_COMMAND(formats, "formats", "List the payload formats and decode profiles", setup);

}  // namespace
}  // namespace pvtc::cli
