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
  // ASTC LDR (KHR_texture_compression_astc_ldr): one code per footprint and step packing, as Mesa's
  // util/format has one pipe_format per ASTC footprint. "Rgb": 3 steps in R, G, B (A = 255); "Rgba": 4
  // steps. 3D footprints (WxHxD) need OES_texture_compression_astc on the GL side.
  Astc4x4Rgb = 3,
  Astc4x4Rgba = 4,
  Astc5x4Rgb = 5,
  Astc5x4Rgba = 6,
  Astc5x5Rgb = 7,
  Astc5x5Rgba = 8,
  Astc6x5Rgb = 9,
  Astc6x5Rgba = 10,
  Astc6x6Rgb = 11,
  Astc6x6Rgba = 12,
  Astc8x5Rgb = 13,
  Astc8x5Rgba = 14,
  Astc8x6Rgb = 15,
  Astc8x6Rgba = 16,
  Astc8x8Rgb = 17,
  Astc8x8Rgba = 18,
  Astc10x5Rgb = 19,
  Astc10x5Rgba = 20,
  Astc10x6Rgb = 21,
  Astc10x6Rgba = 22,
  Astc10x8Rgb = 23,
  Astc10x8Rgba = 24,
  Astc10x10Rgb = 25,
  Astc10x10Rgba = 26,
  Astc12x10Rgb = 27,
  Astc12x10Rgba = 28,
  Astc12x12Rgb = 29,
  Astc12x12Rgba = 30,
  Astc3x3x3Rgb = 31,
  Astc3x3x3Rgba = 32,
  Astc4x3x3Rgb = 33,
  Astc4x3x3Rgba = 34,
  Astc4x4x3Rgb = 35,
  Astc4x4x3Rgba = 36,
  Astc4x4x4Rgb = 37,
  Astc4x4x4Rgba = 38,
  Astc5x4x4Rgb = 39,
  Astc5x4x4Rgba = 40,
  Astc5x5x4Rgb = 41,
  Astc5x5x4Rgba = 42,
  Astc5x5x5Rgb = 43,
  Astc5x5x5Rgba = 44,
  Astc6x5x5Rgb = 45,
  Astc6x5x5Rgba = 46,
  Astc6x6x5Rgb = 47,
  Astc6x6x5Rgba = 48,
  Astc6x6x6Rgb = 49,
  Astc6x6x6Rgba = 50,
};

// What kind of block codec a format is: the command line's -f names a family, an ASTC family member
// is then chosen by footprint and steps per group (astc_format below).
enum class FormatFamily : uint8_t { Raw, PVTC, EPVTC, Astc };

// How a group's texels are ordered in the payload.
enum class Layout : uint8_t {
  Linear = 0,      // raw voxels, x fastest, then y, then z
  BlockArray = 1,  // Z layers of 4×4×1 blocks, row-major within a layer (GL_TEXTURE_2D_ARRAY, DDS volume)
  VtcBricks = 2,   // NV_texture_compression_vtc GL_TEXTURE_3D order (4×4×4 bricks)
};

// Texels of one block along x, y and z (the ASTC term; 1×1×1 for raw voxels, 4×4×1 for BC1/BC2).
struct Footprint {
  uint32_t x = 1, y = 1, z = 1;
  constexpr bool operator==(const Footprint&) const = default;
  constexpr uint32_t texels() const { return x * y * z; }
};

struct FormatInfo {
  Format format;
  std::string_view name;         // as in files and reports: "raw", "pvtc", "epvtc", "astc-5x5-rgba"
  FormatFamily family;           // what -f names: raw, pvtc, epvtc, astc
  std::string_view block_codec;  // "R8", "BC1", "BC2", "ASTC 5x5"
  uint32_t steps_per_group;      // time steps packed in one group
  Footprint block;               // texels per block (1×1×1 for raw)
  uint32_t block_bytes;          // bytes per block (1 for raw: one voxel)
  std::string_view dds_fourcc;   // empty if the format has no DDS FourCC
  uint16_t container_version;    // the first container format version that can hold it
  std::string_view description;
};

namespace format_detail {
constexpr FormatInfo astc_row(Format f, std::string_view name, std::string_view codec, uint32_t steps, uint32_t w,
                              uint32_t h, uint32_t d, std::string_view description) {
  return {f, name, FormatFamily::Astc, codec, steps, {w, h, d}, 16, "", 2, description};
}
}  // namespace format_detail

inline constexpr FormatInfo kFormats[] = {
    {Format::Raw, "raw", FormatFamily::Raw, "R8", 1, {1, 1, 1}, 1, "", 1, "uncompressed 8-bit voxels"},
    {Format::PVTC,
     "pvtc",
     FormatFamily::PVTC,
     "BC1",
     3,
     {4, 4, 1},
     8,
     "DXT1",
     1,
     "three steps in the R, G, B channels of DXT1/BC1"},
    {Format::EPVTC,
     "epvtc",
     FormatFamily::EPVTC,
     "BC2",
     3,
     {4, 4, 1},
     16,
     "DXT3",
     1,
     "PVTC colour plus a per-voxel 4-bit correction code (DXT3/BC2)"},
#define astc_row format_detail::astc_row
    astc_row(Format::Astc4x4Rgb, "astc-4x4-rgb", "ASTC 4x4", 3, 4, 4, 1, "three steps in R, G, B of ASTC 4x4 blocks"),
    astc_row(Format::Astc4x4Rgba, "astc-4x4-rgba", "ASTC 4x4", 4, 4, 4, 1,
             "four steps in R, G, B, A of ASTC 4x4 blocks"),
    astc_row(Format::Astc5x4Rgb, "astc-5x4-rgb", "ASTC 5x4", 3, 5, 4, 1, "three steps in R, G, B of ASTC 5x4 blocks"),
    astc_row(Format::Astc5x4Rgba, "astc-5x4-rgba", "ASTC 5x4", 4, 5, 4, 1,
             "four steps in R, G, B, A of ASTC 5x4 blocks"),
    astc_row(Format::Astc5x5Rgb, "astc-5x5-rgb", "ASTC 5x5", 3, 5, 5, 1, "three steps in R, G, B of ASTC 5x5 blocks"),
    astc_row(Format::Astc5x5Rgba, "astc-5x5-rgba", "ASTC 5x5", 4, 5, 5, 1,
             "four steps in R, G, B, A of ASTC 5x5 blocks"),
    astc_row(Format::Astc6x5Rgb, "astc-6x5-rgb", "ASTC 6x5", 3, 6, 5, 1, "three steps in R, G, B of ASTC 6x5 blocks"),
    astc_row(Format::Astc6x5Rgba, "astc-6x5-rgba", "ASTC 6x5", 4, 6, 5, 1,
             "four steps in R, G, B, A of ASTC 6x5 blocks"),
    astc_row(Format::Astc6x6Rgb, "astc-6x6-rgb", "ASTC 6x6", 3, 6, 6, 1, "three steps in R, G, B of ASTC 6x6 blocks"),
    astc_row(Format::Astc6x6Rgba, "astc-6x6-rgba", "ASTC 6x6", 4, 6, 6, 1,
             "four steps in R, G, B, A of ASTC 6x6 blocks"),
    astc_row(Format::Astc8x5Rgb, "astc-8x5-rgb", "ASTC 8x5", 3, 8, 5, 1, "three steps in R, G, B of ASTC 8x5 blocks"),
    astc_row(Format::Astc8x5Rgba, "astc-8x5-rgba", "ASTC 8x5", 4, 8, 5, 1,
             "four steps in R, G, B, A of ASTC 8x5 blocks"),
    astc_row(Format::Astc8x6Rgb, "astc-8x6-rgb", "ASTC 8x6", 3, 8, 6, 1, "three steps in R, G, B of ASTC 8x6 blocks"),
    astc_row(Format::Astc8x6Rgba, "astc-8x6-rgba", "ASTC 8x6", 4, 8, 6, 1,
             "four steps in R, G, B, A of ASTC 8x6 blocks"),
    astc_row(Format::Astc8x8Rgb, "astc-8x8-rgb", "ASTC 8x8", 3, 8, 8, 1, "three steps in R, G, B of ASTC 8x8 blocks"),
    astc_row(Format::Astc8x8Rgba, "astc-8x8-rgba", "ASTC 8x8", 4, 8, 8, 1,
             "four steps in R, G, B, A of ASTC 8x8 blocks"),
    astc_row(Format::Astc10x5Rgb, "astc-10x5-rgb", "ASTC 10x5", 3, 10, 5, 1,
             "three steps in R, G, B of ASTC 10x5 blocks"),
    astc_row(Format::Astc10x5Rgba, "astc-10x5-rgba", "ASTC 10x5", 4, 10, 5, 1,
             "four steps in R, G, B, A of ASTC 10x5 blocks"),
    astc_row(Format::Astc10x6Rgb, "astc-10x6-rgb", "ASTC 10x6", 3, 10, 6, 1,
             "three steps in R, G, B of ASTC 10x6 blocks"),
    astc_row(Format::Astc10x6Rgba, "astc-10x6-rgba", "ASTC 10x6", 4, 10, 6, 1,
             "four steps in R, G, B, A of ASTC 10x6 blocks"),
    astc_row(Format::Astc10x8Rgb, "astc-10x8-rgb", "ASTC 10x8", 3, 10, 8, 1,
             "three steps in R, G, B of ASTC 10x8 blocks"),
    astc_row(Format::Astc10x8Rgba, "astc-10x8-rgba", "ASTC 10x8", 4, 10, 8, 1,
             "four steps in R, G, B, A of ASTC 10x8 blocks"),
    astc_row(Format::Astc10x10Rgb, "astc-10x10-rgb", "ASTC 10x10", 3, 10, 10, 1,
             "three steps in R, G, B of ASTC 10x10 blocks"),
    astc_row(Format::Astc10x10Rgba, "astc-10x10-rgba", "ASTC 10x10", 4, 10, 10, 1,
             "four steps in R, G, B, A of ASTC 10x10 blocks"),
    astc_row(Format::Astc12x10Rgb, "astc-12x10-rgb", "ASTC 12x10", 3, 12, 10, 1,
             "three steps in R, G, B of ASTC 12x10 blocks"),
    astc_row(Format::Astc12x10Rgba, "astc-12x10-rgba", "ASTC 12x10", 4, 12, 10, 1,
             "four steps in R, G, B, A of ASTC 12x10 blocks"),
    astc_row(Format::Astc12x12Rgb, "astc-12x12-rgb", "ASTC 12x12", 3, 12, 12, 1,
             "three steps in R, G, B of ASTC 12x12 blocks"),
    astc_row(Format::Astc12x12Rgba, "astc-12x12-rgba", "ASTC 12x12", 4, 12, 12, 1,
             "four steps in R, G, B, A of ASTC 12x12 blocks"),
    astc_row(Format::Astc3x3x3Rgb, "astc-3x3x3-rgb", "ASTC 3x3x3", 3, 3, 3, 3,
             "three steps in R, G, B of ASTC 3x3x3 blocks"),
    astc_row(Format::Astc3x3x3Rgba, "astc-3x3x3-rgba", "ASTC 3x3x3", 4, 3, 3, 3,
             "four steps in R, G, B, A of ASTC 3x3x3 blocks"),
    astc_row(Format::Astc4x3x3Rgb, "astc-4x3x3-rgb", "ASTC 4x3x3", 3, 4, 3, 3,
             "three steps in R, G, B of ASTC 4x3x3 blocks"),
    astc_row(Format::Astc4x3x3Rgba, "astc-4x3x3-rgba", "ASTC 4x3x3", 4, 4, 3, 3,
             "four steps in R, G, B, A of ASTC 4x3x3 blocks"),
    astc_row(Format::Astc4x4x3Rgb, "astc-4x4x3-rgb", "ASTC 4x4x3", 3, 4, 4, 3,
             "three steps in R, G, B of ASTC 4x4x3 blocks"),
    astc_row(Format::Astc4x4x3Rgba, "astc-4x4x3-rgba", "ASTC 4x4x3", 4, 4, 4, 3,
             "four steps in R, G, B, A of ASTC 4x4x3 blocks"),
    astc_row(Format::Astc4x4x4Rgb, "astc-4x4x4-rgb", "ASTC 4x4x4", 3, 4, 4, 4,
             "three steps in R, G, B of ASTC 4x4x4 blocks"),
    astc_row(Format::Astc4x4x4Rgba, "astc-4x4x4-rgba", "ASTC 4x4x4", 4, 4, 4, 4,
             "four steps in R, G, B, A of ASTC 4x4x4 blocks"),
    astc_row(Format::Astc5x4x4Rgb, "astc-5x4x4-rgb", "ASTC 5x4x4", 3, 5, 4, 4,
             "three steps in R, G, B of ASTC 5x4x4 blocks"),
    astc_row(Format::Astc5x4x4Rgba, "astc-5x4x4-rgba", "ASTC 5x4x4", 4, 5, 4, 4,
             "four steps in R, G, B, A of ASTC 5x4x4 blocks"),
    astc_row(Format::Astc5x5x4Rgb, "astc-5x5x4-rgb", "ASTC 5x5x4", 3, 5, 5, 4,
             "three steps in R, G, B of ASTC 5x5x4 blocks"),
    astc_row(Format::Astc5x5x4Rgba, "astc-5x5x4-rgba", "ASTC 5x5x4", 4, 5, 5, 4,
             "four steps in R, G, B, A of ASTC 5x5x4 blocks"),
    astc_row(Format::Astc5x5x5Rgb, "astc-5x5x5-rgb", "ASTC 5x5x5", 3, 5, 5, 5,
             "three steps in R, G, B of ASTC 5x5x5 blocks"),
    astc_row(Format::Astc5x5x5Rgba, "astc-5x5x5-rgba", "ASTC 5x5x5", 4, 5, 5, 5,
             "four steps in R, G, B, A of ASTC 5x5x5 blocks"),
    astc_row(Format::Astc6x5x5Rgb, "astc-6x5x5-rgb", "ASTC 6x5x5", 3, 6, 5, 5,
             "three steps in R, G, B of ASTC 6x5x5 blocks"),
    astc_row(Format::Astc6x5x5Rgba, "astc-6x5x5-rgba", "ASTC 6x5x5", 4, 6, 5, 5,
             "four steps in R, G, B, A of ASTC 6x5x5 blocks"),
    astc_row(Format::Astc6x6x5Rgb, "astc-6x6x5-rgb", "ASTC 6x6x5", 3, 6, 6, 5,
             "three steps in R, G, B of ASTC 6x6x5 blocks"),
    astc_row(Format::Astc6x6x5Rgba, "astc-6x6x5-rgba", "ASTC 6x6x5", 4, 6, 6, 5,
             "four steps in R, G, B, A of ASTC 6x6x5 blocks"),
    astc_row(Format::Astc6x6x6Rgb, "astc-6x6x6-rgb", "ASTC 6x6x6", 3, 6, 6, 6,
             "three steps in R, G, B of ASTC 6x6x6 blocks"),
    astc_row(Format::Astc6x6x6Rgba, "astc-6x6x6-rgba", "ASTC 6x6x6", 4, 6, 6, 6,
             "four steps in R, G, B, A of ASTC 6x6x6 blocks"),
#undef astc_row
};

// The table's value and name, for util/name_table.h's lookups (names_of(kFormats): "raw, pvtc or epvtc").
constexpr Format entry_value(const FormatInfo& i) { return i.format; }
constexpr std::string_view entry_name(const FormatInfo& i) { return i.name; }

inline constexpr NameEntry<FormatFamily> kFormatFamilies[] = {{FormatFamily::Raw, "raw"},
                                                              {FormatFamily::PVTC, "pvtc"},
                                                              {FormatFamily::EPVTC, "epvtc"},
                                                              {FormatFamily::Astc, "astc"}};

// The ASTC format with this footprint and steps per group (3 or 4); nullopt if there is none.
std::optional<Format> astc_format(Footprint block, uint32_t steps_per_group);
inline bool is_astc(Format f);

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

// The texel extent a group is stored at: padded up to whole blocks (replicating the last row, column or
// layer); z is padded only by 3D footprints. Raw groups are not padded.
Extent3 padded_extent(Format f, Extent3 e);
// Blocks along x, y and z (blocks_z = Z for 2D footprints: one layer of blocks per z).
uint32_t blocks_x(Format f, Extent3 e);
uint32_t blocks_y(Format f, Extent3 e);
uint32_t blocks_z(Format f, Extent3 e);
// Bytes of one decoded-from-disk group payload (before stage-1 compression); nullopt on overflow.
std::optional<uint64_t> group_bytes(Format f, Extent3 e);

inline bool is_astc(Format f) { return format_info(f).family == FormatFamily::Astc; }

}  // namespace pvtc
