#include "container/write.h"

#include <tbb/parallel_pipeline.h>

#include <stdexcept>
#include <thread>

#include "container/header_bytes.h"
#include "container/part.h"
#include "container/stage1.h"

namespace pvtc {

namespace {

// A group's steps as read: shared, so a padded last group holds its repeated step once.
using GroupSteps = std::vector<std::shared_ptr<const std::vector<uint8_t>>>;
using GroupRead = std::function<GroupSteps(uint32_t group)>;
using GroupEncode = std::function<std::vector<uint8_t>(uint32_t group, GroupSteps steps)>;

// Where the stored groups go, in order: a container, or a part file.
using GroupSink = std::function<void(std::span<const uint8_t> stored, uint64_t decoded_size)>;

// The pipeline every writer shares: groups [first, end) `read` in group order on one thread, `encode` and
// stage 1 on several, handed to `add` in group order; at most `tokens` groups in flight.
void write_groups(const ContainerHeader& header, uint32_t first, uint32_t end, size_t tokens, const GroupRead& read,
                  const GroupEncode& encode, const GroupSink& add, const Progress& progress) {
  const uint32_t groups = end - first;
  const uint64_t decoded = *group_bytes(header.format, header.extent);
  uint32_t next = first;
  // The stored bytes and the steps read live in slots owned here, not in the items passed between filters:
  // when a filter throws, oneTBB cancels the pipeline without destroying the items buffered between filters,
  // which leaked them. At most `tokens` groups are in flight and they enter in order, so group g can use slot
  // g % tokens.
  std::vector<std::vector<uint8_t>> slots(tokens);
  std::vector<GroupSteps> inputs(tokens);
  report(progress, "encode", 0, groups);
  if (groups == 0) return;
  tbb::parallel_pipeline(
      tokens,
      tbb::make_filter<void, uint32_t>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& fc) -> uint32_t {
        if (next == end) {
          fc.stop();
          return 0;
        }
        if (read) inputs[next % tokens] = read(next);
        return next++;
      }) & tbb::make_filter<uint32_t, uint32_t>(tbb::filter_mode::parallel, [&](uint32_t g) {
        std::vector<uint8_t> payload = encode(g, std::move(inputs[g % tokens]));
        inputs[g % tokens] = {};
        if (payload.size() != decoded)
          throw std::invalid_argument(describe_group(header, g) + " was built with " + std::to_string(payload.size()) +
                                      " bytes where " + std::to_string(decoded) + " are expected");
        // Without stage 1 the payload is what is stored: moved, not copied.
        slots[g % tokens] =
            header.stage1 == Stage1::None ? std::move(payload) : stage1_compress(header.stage1, payload);
        return g;
      }) & tbb::make_filter<uint32_t, void>(tbb::filter_mode::serial_in_order, [&](uint32_t g) {
        std::vector<uint8_t>& stored = slots[g % tokens];
        add(stored, decoded);
        stored = {};
        report(progress, "encode", g + 1 - first, groups);
      }));
}

// write_groups into a new container at `path`, committed once every group is in.
void write_file(const std::filesystem::path& path, const ContainerHeader& header, size_t tokens, const GroupRead& read,
                const GroupEncode& encode, const Progress& progress) {
  ContainerWriter writer(path, header);
  const uint32_t groups = uint32_t(container_layout::groups_for(header.format, header.steps));
  write_groups(
      header, 0, groups, tokens, read, encode,
      [&](std::span<const uint8_t> stored, uint64_t decoded) { writer.add_stored(stored, decoded); }, progress);
  writer.commit();
}

}  // namespace

void write_container(const std::filesystem::path& path, const ContainerHeader& header, const GroupProducer& produce,
                     const Progress& progress) {
  // Enough groups in flight to keep every thread busy, few enough to bound memory.
  const size_t tokens = 2 * std::max(1u, std::thread::hardware_concurrency());
  write_file(
      path, header, tokens, {}, [&](uint32_t g, GroupSteps) { return produce(g); }, progress);
}

namespace {

// The read and encode stages of a stream: the steps of each group in order (padding repeats the last step
// read), and the group's encoding.
struct StreamStages {
  GroupRead read;
  GroupEncode encode;
};

StreamStages stream_stages(const ContainerHeader& h, const StepSource& source, const EncodeOptions& opt) {
  const uint32_t per_group = format_info(opt.format).steps_per_group;
  struct Last {
    std::shared_ptr<const std::vector<uint8_t>> step;  // the step read last, which padding repeats
    uint32_t t = UINT32_MAX;
  };
  auto last = std::make_shared<Last>();
  auto read = [h, &source, opt, per_group, last](uint32_t g) {
    // Padding repeats a step of its own group only: the previous group's last step need not be held.
    last->step.reset();
    GroupSteps steps;
    for (uint32_t c = 0; c < per_group; ++c) {
      const uint32_t t = group_step(opt.format, g, c, h.steps);
      if (t != last->t) {
        if (last->t != UINT32_MAX && t != last->t + 1)
          throw std::logic_error("write_stream: step " + std::to_string(t) + " out of order");
        std::vector<uint8_t> voxels = source.read(t);
        if (voxels.size() != h.extent.voxels())
          throw std::invalid_argument("write_stream: step " + std::to_string(t) + " has " +
                                      std::to_string(voxels.size()) + " voxels where " +
                                      std::to_string(h.extent.voxels()) + " are expected");
        last->step = std::make_shared<const std::vector<uint8_t>>(std::move(voxels));
        last->t = t;
      }
      steps.push_back(last->step);
    }
    return steps;
  };
  auto encode = [opt, extent = h.extent](uint32_t, GroupSteps steps) {
    std::vector<std::span<const uint8_t>> views;
    for (const auto& s : steps) views.emplace_back(*s);
    return encode_group(opt, extent, views);
  };
  return {read, encode};
}

// Two groups, one read while the other encodes (the encoding itself is parallel, codec/group_codec.h), unless
// two groups' steps pass this: then one at a time, so a 512³ group (3 × 128 MiB of steps) stays within the
// gigabyte a machine of such data is sure to have (docs/bench-memory.md).
constexpr uint64_t kTwoGroupBudget = uint64_t(512) << 20;

size_t stream_tokens(const ContainerHeader& h) {
  const uint64_t group_steps = uint64_t(format_info(h.format).steps_per_group) * h.extent.voxels();
  return 2 * group_steps <= kTwoGroupBudget ? 2 : 1;
}

}  // namespace

void write_stream(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                  const Progress& progress) {
  write_stream(path, source, opt, stage1, RangeOrigin::Data, progress);
}

void write_stream(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                  RangeOrigin origin, const Progress& progress) {
  const ContainerHeader h = header_for(source, opt, stage1, origin);
  const StreamStages stages = stream_stages(h, source, opt);
  write_file(path, h, stream_tokens(h), stages.read, stages.encode, progress);
}

void write_part(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                PartSpec part, const std::string& input_id, const Progress& progress) {
  write_part(path, source, opt, stage1, RangeOrigin::Data, part, input_id, progress);
}

void write_part(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                RangeOrigin origin, PartSpec part, const std::string& input_id, const Progress& progress) {
  const ContainerHeader h = header_for(source, opt, stage1, origin);
  const auto [first, end] = part_groups(container_layout::groups_for(h.format, h.steps), part);
  PartWriter writer(path, h, part, first, end - first, input_id);
  const StreamStages stages = stream_stages(h, source, opt);
  write_groups(
      h, first, end, stream_tokens(h), stages.read, stages.encode,
      [&](std::span<const uint8_t> stored, uint64_t decoded) { writer.add_stored(stored, decoded); }, progress);
  writer.commit();
}

namespace {
ContainerHeader header(Extent3 extent, Spacing3 spacing, ValueRange range, uint32_t steps, const EncodeOptions& opt,
                       Stage1 stage1) {
  ContainerHeader h;
  h.format = opt.format;
  h.layout = opt.format == Format::Raw ? Layout::Linear : Layout::BlockArray;
  h.stage1 = stage1;
  h.extent = extent;
  h.spacing = spacing;
  h.steps = steps;
  h.range = range;
  h.encoding = opt;
  return h;
}
}  // namespace

ContainerHeader header_for(const Animation& a, const EncodeOptions& opt, Stage1 stage1) {
  return header(a.extent, a.spacing, a.range, a.step_count(), opt, stage1);
}

ContainerHeader header_for(const StepSource& s, const EncodeOptions& opt, Stage1 stage1, RangeOrigin origin) {
  ContainerHeader h = header(s.extent, s.spacing, s.range, s.steps, opt, stage1);
  h.range_origin = origin;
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
