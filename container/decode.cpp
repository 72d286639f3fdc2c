#include "container/decode.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "codec/profile.h"
#include "util/error.h"

namespace pvtc {

DecodeOptions decode_options_for(const ContainerHeader& h, std::string_view profile, bool no_ccc) {
  DecodeOptions d;
  if (profile == "auto") {
    d.profile = h.encoding.profile;
  } else {
    const auto p = parse_profile(profile);
    if (!p)
      throw FieldError("{profile} must be auto, " + profile_names(" or ") + ", not '" + std::string(profile) + "'");
    d.profile = *p;
  }
  d.ccc = h.encoding.ccc;
  d.apply_ccc = !no_ccc;
  return d;
}

namespace {
void require_block_layout(const ContainerReader& reader) {
  if (reader.header().layout == Layout::VtcBricks)
    throw FileError(reader.path(),
                    "holds groups in the VTC brick layout, which is decoded on the GPU only; "
                    "re-encode it with the block-array layout");
}
}  // namespace

Animation decode_container(const ContainerReader& reader, const DecodeOptions& opt, const Progress& progress) {
  const ContainerHeader& h = reader.header();
  require_block_layout(reader);
  Animation a;
  a.extent = h.extent;
  a.spacing = h.spacing;
  a.range = h.range;
  a.steps.reserve(h.steps);
  GroupBuffers buffers;  // one read buffer for every group
  for (uint32_t g = 0; g < reader.group_count(); ++g) {
    std::vector<std::vector<uint8_t>> steps;
    try {
      steps = decode_group(h.format, h.extent, reader.read_group_into(g, buffers), opt);
    } catch (const std::invalid_argument& e) {
      throw FileError(reader.path(), describe_group(h, g) + " cannot be decoded: " + e.what());
    }
    for (auto& s : steps)
      if (a.steps.size() < h.steps) a.steps.push_back(std::move(s));
    report(progress, "decoding", g + 1, reader.group_count());
  }
  if (a.steps.size() != h.steps)
    throw FileError(reader.path(), "its groups hold " + std::to_string(a.steps.size()) + " steps, the header says " +
                                       std::to_string(h.steps));
  return a;
}

StepSource decoded_steps(const ContainerReader& reader, const DecodeOptions& opt) {
  const ContainerHeader& h = reader.header();
  require_block_layout(reader);
  struct Cache {
    GroupBuffers buffers;
    uint32_t group = UINT32_MAX;
    std::vector<std::vector<uint8_t>> steps;
  };
  auto cache = std::make_shared<Cache>();
  return {h.extent, h.spacing, h.range, h.steps, [&reader, opt, cache](uint32_t t) {
            const ContainerHeader& h = reader.header();
            if (t >= h.steps) throw std::out_of_range("decoded_steps: step " + std::to_string(t));
            const uint32_t g = group_of_step(h.format, t);
            if (g != cache->group) {
              cache->group = UINT32_MAX;
              try {
                cache->steps = decode_group(h.format, h.extent, reader.read_group_into(g, cache->buffers), opt);
              } catch (const std::invalid_argument& e) {
                throw FileError(reader.path(), describe_group(h, g) + " cannot be decoded: " + e.what());
              }
              cache->group = g;
            }
            return cache->steps[channel_of_step(h.format, t)];
          }};
}

std::vector<uint8_t> decode_step(const ContainerReader& reader, uint32_t step, const DecodeOptions& opt) {
  const ContainerHeader& h = reader.header();
  if (step >= h.steps)
    throw UsageError("step " + std::to_string(step) + ": " + reader.path().string() + " has " +
                     std::to_string(h.steps) + " steps");
  require_block_layout(reader);
  const uint32_t g = group_of_step(h.format, step);
  std::vector<std::vector<uint8_t>> steps;
  try {
    steps = decode_group(h.format, h.extent, reader.read_group(g), opt);
  } catch (const std::invalid_argument& e) {
    throw FileError(reader.path(), describe_group(h, g) + " cannot be decoded: " + e.what());
  }
  return std::move(steps[channel_of_step(h.format, step)]);
}

}  // namespace pvtc
