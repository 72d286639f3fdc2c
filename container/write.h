// Writing whole containers: groups produced and stage-1 compressed on several threads (TBB), written in
// group order, so the file is byte-identical for any thread count. Only a bounded number of groups is in
// memory at a time, so a producer that builds each group on demand never needs the whole animation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "codec/group_codec.h"
#include "codec/volume.h"
#include "container/container.h"
#include "container/part.h"
#include "util/progress.h"

namespace pvtc {

// Builds the payload of group g (group_bytes(format, extent) bytes). Called concurrently for different g.
using GroupProducer = std::function<std::vector<uint8_t>(uint32_t group)>;

// Writes group_count(header.format, header.steps) groups from `produce` atomically to `path`. Progress
// reports "encode" per group written.
void write_container(const std::filesystem::path& path, const ContainerHeader& header, const GroupProducer& produce,
                     const Progress& progress = {});

// The header for an animation encoded with `opt` (layout: linear for raw, block-array otherwise).
ContainerHeader header_for(const Animation& a, const EncodeOptions& opt, Stage1 stage1);
// A stream's range may come from elsewhere than its voxels (RangeOrigin), which the header records.
ContainerHeader header_for(const StepSource& s, const EncodeOptions& opt, Stage1 stage1,
                           RangeOrigin origin = RangeOrigin::Data);

// A streamed animation into a container, byte-identical to write_animation() of the same steps. The steps
// are read in order on one thread while the previous group encodes, and at most two groups' steps are held
// (one where two would pass 512 MiB; a group's encoding is parallel in itself), so memory does not grow with
// the number of steps.
void write_stream(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                  const Progress& progress = {});
// The same, with the header recording where the source's range came from (Data: the call above).
void write_stream(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                  RangeOrigin origin, const Progress& progress = {});

// Part `part` of a streamed encode (container/part.h): the groups part_groups() gives it, read, encoded and
// stage-1 compressed as write_stream() does, into a part file that merge_parts() joins with the others.
// `input_id` names the input, so that parts of different inputs are not merged.
void write_part(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                PartSpec part, const std::string& input_id, const Progress& progress = {});
void write_part(const std::filesystem::path& path, const StepSource& source, const EncodeOptions& opt, Stage1 stage1,
                RangeOrigin origin, PartSpec part, const std::string& input_id, const Progress& progress = {});

// An animation into a container: each group from group_step() and encode_group() (codec/group_codec.h).
void write_animation(const std::filesystem::path& path, const Animation& a, const EncodeOptions& opt, Stage1 stage1,
                     const Progress& progress = {});

}  // namespace pvtc
