// Container input: every group read (checksum verified by the container) and decoded with the ideal
// profile; padding steps of the last group are dropped.
#include <string>

#include "codec/group_codec.h"
#include "container/container.h"
#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

Animation read_container(const std::filesystem::path& path, const Progress& progress) {
  ContainerReader reader = ContainerReader::open(path);
  const ContainerHeader& h = reader.header();
  if (h.layout == Layout::VtcBricks)
    throw FileError(path, "holds groups in the VTC brick layout, which is decoded on the GPU only; re-encode it "
                          "with the block-array layout to import it");
  Animation a;
  a.extent = h.extent;
  a.spacing = h.spacing;
  a.range = h.range;
  a.steps.reserve(h.steps);
  DecodeOptions decode;
  decode.ccc = h.encoding.ccc;
  const uint32_t per_group = format_info(h.format).steps_per_group;
  for (uint32_t g = 0; g < reader.group_count(); ++g) {
    std::vector<std::vector<uint8_t>> steps;
    try {
      steps = decode_group(h.format, h.extent, reader.read_group(g), decode);
    } catch (const std::invalid_argument& e) {
      throw FileError(path, "group " + std::to_string(g) + " cannot be decoded: " + e.what());
    }
    for (uint32_t c = 0; c < steps.size() && a.steps.size() < h.steps && c < per_group; ++c)
      a.steps.push_back(std::move(steps[c]));
    report(progress, "decoding", g + 1, reader.group_count());
  }
  if (a.steps.size() != h.steps)
    throw FileError(path, "its groups hold " + std::to_string(a.steps.size()) + " steps, the header says " +
                              std::to_string(h.steps));
  return a;
}

}  // namespace pvtc::io
