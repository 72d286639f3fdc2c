// DDS export of one group (SPEC §5): a file holding exactly the payload bytes the GPU receives, so that
// standard texture tools can open them.
//   default: legacy header, a volume texture (DDSD_DEPTH, DDSCAPS2_VOLUME, depth = Z) with FourCC DXT1 for
//            PVTC and DXT3 for E-PVTC; its Z slices are consecutive 2D block images, the payload's
//            block-array layout unchanged. Raw groups: an uncompressed 8-bit luminance (L8) volume.
//            OpenImageIO 2.4 reads these.
//   dx10:    the DX10 extended header, a 2D texture array of Z layers (BC1_UNORM, BC2_UNORM or R8_UNORM).
// Width and height are the true (unpadded) X and Y; the blocks cover the padded size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc {

struct DdsOptions {
  bool dx10 = false;
};

// DXGI_FORMAT values of the DX10 header.
inline constexpr uint32_t kDxgiR8Unorm = 61, kDxgiBc1Unorm = 71, kDxgiBc2Unorm = 74;

// The header bytes ("DDS " magic included) for a group of `format` and `extent` in the block-array
// (raw: linear) layout.
std::vector<uint8_t> dds_header(Format format, Extent3 extent, const DdsOptions& opt = {});

// Header plus payload; throws std::invalid_argument unless payload has group_bytes(format, extent) bytes.
std::vector<uint8_t> dds_file(Format format, Extent3 extent, std::span<const uint8_t> payload,
                              const DdsOptions& opt = {});

// The same, written atomically (util/atomic_file.h).
void write_dds(const std::filesystem::path& path, Format format, Extent3 extent, std::span<const uint8_t> payload,
               const DdsOptions& opt = {});

}  // namespace pvtc
