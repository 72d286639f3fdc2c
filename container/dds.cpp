#include "container/dds.h"

#include <stdexcept>
#include <string>

#include "util/atomic_file.h"
#include "util/endian.h"

namespace pvtc {

namespace {

// Field values and offsets of the DDS header (Microsoft's "DDS_HEADER structure" documentation).
constexpr uint32_t kDdsdCaps = 0x1, kDdsdHeight = 0x2, kDdsdWidth = 0x4, kDdsdPitch = 0x8, kDdsdPixelFormat = 0x1000,
                   kDdsdMipMapCount = 0x20000, kDdsdLinearSize = 0x80000, kDdsdDepth = 0x800000;
constexpr uint32_t kDdpfFourCC = 0x4, kDdpfLuminance = 0x20000;
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000;
constexpr uint32_t kCaps2Volume = 0x200000;
constexpr uint32_t kDimensionTexture2D = 3;

constexpr size_t kLegacyBytes = 4 + 124, kDx10Bytes = 20;
constexpr size_t kFlagsAt = 8, kHeightAt = 12, kWidthAt = 16, kPitchAt = 20, kDepthAt = 24, kMipsAt = 28;
constexpr size_t kPfSizeAt = 76, kPfFlagsAt = 80, kPfFourCCAt = 84, kPfBitsAt = 88, kPfRMaskAt = 92;
constexpr size_t kCapsAt = 108, kCaps2At = 112;

uint32_t fourcc(std::string_view s) {
  return uint32_t(s[0]) | uint32_t(s[1]) << 8 | uint32_t(s[2]) << 16 | uint32_t(s[3]) << 24;
}

}  // namespace

std::vector<uint8_t> dds_header(Format format, Extent3 extent, const DdsOptions& opt) {
  const FormatInfo& info = format_info(format);
  if (is_astc(format))
    throw std::invalid_argument("DDS has no ASTC format: " + std::string(info.name) + " groups are exported as KTX");
  const bool raw = format == Format::Raw;
  std::vector<uint8_t> h(kLegacyBytes + (opt.dx10 ? kDx10Bytes : 0), 0);
  uint8_t* p = h.data();
  store_le32(p, fourcc("DDS "));
  store_le32(p + 4, 124);
  uint32_t flags = kDdsdCaps | kDdsdHeight | kDdsdWidth | kDdsdPixelFormat | kDdsdMipMapCount;
  // Pitch: bytes per row for uncompressed data; linear size: bytes of one 2D slice (one layer) for
  // block-compressed data, as DirectXTex writes it.
  uint64_t pitch =
      raw ? uint64_t(extent.x) : uint64_t(blocks_x(format, extent)) * blocks_y(format, extent) * info.block_bytes;
  if (pitch > UINT32_MAX) throw std::invalid_argument("a DDS slice of " + extent.to_string() + " exceeds 4 GiB");
  flags |= raw ? kDdsdPitch : kDdsdLinearSize;
  if (!opt.dx10) flags |= kDdsdDepth;
  store_le32(p + kFlagsAt, flags);
  store_le32(p + kHeightAt, extent.y);
  store_le32(p + kWidthAt, extent.x);
  store_le32(p + kPitchAt, uint32_t(pitch));
  store_le32(p + kDepthAt, opt.dx10 ? 0 : extent.z);
  store_le32(p + kMipsAt, 1);
  store_le32(p + kPfSizeAt, 32);
  if (opt.dx10) {
    store_le32(p + kPfFlagsAt, kDdpfFourCC);
    store_le32(p + kPfFourCCAt, fourcc("DX10"));
  } else if (raw) {
    store_le32(p + kPfFlagsAt, kDdpfLuminance);
    store_le32(p + kPfBitsAt, 8);
    store_le32(p + kPfRMaskAt, 0xFF);
  } else {
    store_le32(p + kPfFlagsAt, kDdpfFourCC);
    store_le32(p + kPfFourCCAt, fourcc(info.dds_fourcc));
  }
  store_le32(p + kCapsAt, opt.dx10 ? kCapsTexture : kCapsTexture | kCapsComplex);
  store_le32(p + kCaps2At, opt.dx10 ? 0 : kCaps2Volume);
  if (opt.dx10) {
    uint8_t* d = p + kLegacyBytes;
    store_le32(d, raw ? kDxgiR8Unorm : format == Format::PVTC ? kDxgiBc1Unorm : kDxgiBc2Unorm);
    store_le32(d + 4, kDimensionTexture2D);
    store_le32(d + 8, 0);          // miscFlag: not a cube map
    store_le32(d + 12, extent.z);  // arraySize: one layer per z-slice
    store_le32(d + 16, 0);         // miscFlags2: alpha mode unknown
  }
  return h;
}

std::vector<uint8_t> dds_file(Format format, Extent3 extent, std::span<const uint8_t> payload, const DdsOptions& opt) {
  auto expected = group_bytes(format, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(format)) + " group of " + extent.to_string() + " has " +
                                (expected ? std::to_string(*expected) : std::string("too many")) + " bytes, not " +
                                std::to_string(payload.size()));
  std::vector<uint8_t> out = dds_header(format, extent, opt);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void write_dds(const std::filesystem::path& path, Format format, Extent3 extent, std::span<const uint8_t> payload,
               const DdsOptions& opt) {
  auto expected = group_bytes(format, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(format)) + " group of " + extent.to_string() +
                                " has the wrong payload size " + std::to_string(payload.size()));
  AtomicFile file(path);
  file.write(dds_header(format, extent, opt));
  file.write(payload);
  file.commit();
}

}  // namespace pvtc
