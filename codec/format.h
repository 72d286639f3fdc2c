// The payload formats of the project, described once as a table (in the manner of Mesa's util/format):
// every part that needs a format's facts (block size, steps per group, DDS FourCC) reads them here.
// GL enums are deliberately absent: codec/ knows nothing of GL (gpu/ maps formats to GL in its own table).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "codec/volume.h"
#include "util/name_table.h"

namespace pvtc {

enum class Format : uint8_t {
  Raw = 0,    // one 8-bit step per group, x fastest
  PVTC = 1,   // BC1/DXT1: three steps in R, G, B (SPEC §4)
  EPVTC = 2,  // BC2/DXT3: PVTC colour + per-voxel 4-bit CCC in alpha (SPEC §4)
};

// How a group's texels are ordered in the payload.
enum class Layout : uint8_t {
  Linear = 0,      // raw voxels, x fastest, then y, then z
  BlockArray = 1,  // Z layers of 4×4×1 blocks, row-major within a layer (GL_TEXTURE_2D_ARRAY, DDS volume)
  VtcBricks = 2,   // NV_texture_compression_vtc GL_TEXTURE_3D order (4×4×4 bricks)
};

struct FormatInfo {
  Format format;
  std::string_view name;         // as on the command line and in files: "raw", "pvtc", "epvtc"
  std::string_view block_codec;  // "R8", "BC1", "BC2"
  uint32_t steps_per_group;      // time steps packed in one group
  uint32_t block_width;          // texels per block along x and y (1 for raw)
  uint32_t block_bytes;          // bytes per block (1 for raw: one voxel)
  std::string_view dds_fourcc;   // empty if the format has no DDS FourCC
  std::string_view description;
};

inline constexpr FormatInfo kFormats[] = {
    {Format::Raw, "raw", "R8", 1, 1, 1, "", "uncompressed 8-bit voxels"},
    {Format::PVTC, "pvtc", "BC1", 3, 4, 8, "DXT1", "three steps in the R, G, B channels of DXT1/BC1"},
    {Format::EPVTC, "epvtc", "BC2", 3, 4, 16, "DXT3", "PVTC colour plus a per-voxel 4-bit correction code (DXT3/BC2)"},
};

// The table's value and name, for util/name_table.h's lookups (names_of(kFormats): "raw, pvtc or epvtc").
constexpr Format entry_value(const FormatInfo& i) { return i.format; }
constexpr std::string_view entry_name(const FormatInfo& i) { return i.name; }

inline constexpr NameEntry<Layout> kLayoutNames[] = {
    {Layout::Linear, "linear"}, {Layout::BlockArray, "block-array"}, {Layout::VtcBricks, "vtc"}};

const FormatInfo& format_info(Format f);
std::optional<Format> parse_format(std::string_view name);
std::string_view to_string(Format f);
std::string_view to_string(Layout l);
std::optional<Layout> parse_layout(std::string_view name);

// Number of groups for T steps; the last group of a 3-step format repeats its last real step.
uint32_t group_count(Format f, uint32_t steps);
// The real step held in channel c of group g (padding repeats step T-1).
uint32_t group_step(Format f, uint32_t group, uint32_t channel, uint32_t steps);
// Group and channel that hold step t.
inline uint32_t group_of_step(Format f, uint32_t t) { return t / format_info(f).steps_per_group; }
inline uint32_t channel_of_step(Format f, uint32_t t) { return t % format_info(f).steps_per_group; }

// The texel extent a group is stored at: x and y padded up to whole blocks (replicating the last
// row/column), z unchanged. Raw groups are not padded.
Extent3 padded_extent(Format f, Extent3 e);
// Blocks per layer along x and y.
uint32_t blocks_x(Format f, Extent3 e);
uint32_t blocks_y(Format f, Extent3 e);
// Bytes of one decoded-from-disk group payload (before stage-1 compression); nullopt on overflow.
std::optional<uint64_t> group_bytes(Format f, Extent3 e);

}  // namespace pvtc
