// Decoding a whole container back to 8-bit steps: the one loop that `pvtc decode`, the importers (a
// container as input) and anything else that wants every step use. Padding steps of the last group are
// dropped; every group is checksum-verified by the reader.
#pragma once

#include <string_view>

#include "codec/group_codec.h"
#include "codec/volume.h"
#include "container/container.h"
#include "util/progress.h"

namespace pvtc {

// Decode options for a file: `profile` "auto" takes the profile the file was encoded for, else a profile
// name (UsageError otherwise); the CCC formula is the file's; apply_ccc unless `no_ccc`.
DecodeOptions decode_options_for(const ContainerHeader& h, std::string_view profile, bool no_ccc);

// Every real step of the file, decoded under `opt`. FileError naming the file and the group on any problem
// (including a VTC-layout file, which only the GPU decodes).
Animation decode_container(const ContainerReader& reader, const DecodeOptions& opt, const Progress& progress = {});

// The real steps of the file decoded under `opt`, a group at a time (the last group decoded is kept), for
// writers and comparisons that take a step at a time: memory is one group, whatever the step count. Any
// order works; increasing order decodes each group once. Errors as decode_container(). `reader` must outlive
// the source.
StepSource decoded_steps(const ContainerReader& reader, const DecodeOptions& opt);

// One real step of the file (its group decoded, the other channels dropped): UsageError for a step the file
// lacks, FileError as decode_container().
std::vector<uint8_t> decode_step(const ContainerReader& reader, uint32_t step, const DecodeOptions& opt);

}  // namespace pvtc
