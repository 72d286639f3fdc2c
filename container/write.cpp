#include "container/write.h"

#include <tbb/parallel_pipeline.h>

#include <stdexcept>
#include <thread>

#include "container/header_bytes.h"
#include "container/stage1.h"

namespace pvtc {

void write_container(const std::filesystem::path& path, const ContainerHeader& header, const GroupProducer& produce,
                     const Progress& progress) {
  ContainerWriter writer(path, header);
  const uint32_t groups = uint32_t(container_layout::groups_for(header.format, header.steps));
  const uint64_t decoded = *group_bytes(header.format, header.extent);
  uint32_t next = 0;
  // Enough groups in flight to keep every thread busy, few enough to bound memory.
  const size_t tokens = 2 * std::max(1u, std::thread::hardware_concurrency());
  // The stored bytes live in slots owned here, not in the items passed between filters: when a filter throws,
  // oneTBB cancels the pipeline without destroying the items buffered between filters, which leaked them.
  // At most `tokens` groups are in flight and they enter in order, so group g can use slot g % tokens.
  std::vector<std::vector<uint8_t>> slots(tokens);
  report(progress, "encode", 0, groups);
  tbb::parallel_pipeline(
      tokens,
      tbb::make_filter<void, uint32_t>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& fc) -> uint32_t {
        if (next == groups) {
          fc.stop();
          return 0;
        }
        return next++;
      }) & tbb::make_filter<uint32_t, uint32_t>(tbb::filter_mode::parallel, [&](uint32_t g) {
        std::vector<uint8_t> payload = produce(g);
        if (payload.size() != decoded)
          throw std::invalid_argument(describe_group(header, g) + " was built with " + std::to_string(payload.size()) +
                                      " bytes where " + std::to_string(decoded) + " are expected");
        slots[g % tokens] = stage1_compress(header.stage1, payload);
        return g;
      }) & tbb::make_filter<uint32_t, void>(tbb::filter_mode::serial_in_order, [&](uint32_t g) {
        std::vector<uint8_t>& stored = slots[g % tokens];
        writer.add_stored(stored, decoded);
        stored = {};
        report(progress, "encode", g + 1, groups);
      }));
  writer.commit();
}

ContainerHeader header_for(const Animation& a, const EncodeOptions& opt, Stage1 stage1) {
  ContainerHeader h;
  h.format = opt.format;
  h.layout = opt.format == Format::Raw ? Layout::Linear : Layout::BlockArray;
  h.stage1 = stage1;
  h.extent = a.extent;
  h.spacing = a.spacing;
  h.steps = a.step_count();
  h.range = a.range;
  h.encoding = opt;
  return h;
}

void write_animation(const std::filesystem::path& path, const Animation& a, const EncodeOptions& opt, Stage1 stage1,
                     const Progress& progress) {
  a.validate();
  ContainerHeader h = header_for(a, opt, stage1);
  const uint32_t per_group = format_info(opt.format).steps_per_group;
  write_container(
      path, h,
      [&](uint32_t g) {
        std::vector<std::span<const uint8_t>> steps;
        for (uint32_t c = 0; c < per_group; ++c) steps.push_back(a.step(group_step(opt.format, g, c, h.steps)));
        return encode_group(opt, a.extent, steps);
      },
      progress);
}

}  // namespace pvtc
