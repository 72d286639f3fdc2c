// KTX 1 export of one ASTC group (issue 26; `pvtc export`): the usual container for ASTC, holding exactly the
// payload bytes the GPU receives. 2D footprints: a 2D array texture of Z layers (one per z), glInternalFormat
// GL_COMPRESSED_RGBA_ASTC_<w>x<h>_KHR; 3D footprints: a 3D texture of depth Z, GL_COMPRESSED_RGBA_ASTC_<w>x<h>x<d>_OES.
// One mip level, no key/value data; width, height and depth are the true (unpadded) extent, the blocks cover the
// padded one (the payload's layout, docs/container-format.md, is KTX's image order unchanged).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc {

// The 12 bytes every KTX 1 file starts with (the KTX 1.1 specification, "Identifier").
inline constexpr uint8_t kKtxIdentifier[12] = {0xAB, 'K', 'T', 'X', ' ', '1', '1', 0xBB, '\r', '\n', 0x1A, '\n'};
inline constexpr size_t kKtxHeaderBytes = 64;

// The GL internal format of an ASTC format's footprint (the KHR/OES extension enums; kept here, as the DDS
// export keeps its DXGI codes, so codec/ needs no GL header). Throws std::invalid_argument for a non-ASTC format.
uint32_t ktx_gl_internal_format(Format format);

// The header (64 bytes) and the one level's imageSize field for a group of `format` and `extent`.
std::vector<uint8_t> ktx_header(Format format, Extent3 extent);

// Header plus payload; throws std::invalid_argument unless the format is ASTC and payload has
// group_bytes(format, extent) bytes.
std::vector<uint8_t> ktx_file(Format format, Extent3 extent, std::span<const uint8_t> payload);

// The same, written atomically (util/atomic_file.h).
void write_ktx(const std::filesystem::path& path, Format format, Extent3 extent, std::span<const uint8_t> payload);

}  // namespace pvtc
