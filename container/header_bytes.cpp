#include "container/header_bytes.h"

#include <cmath>
#include <cstring>

#include "codec/profile.h"
#include "util/checked.h"
#include "util/endian.h"

namespace pvtc::container_layout {

namespace {

bool known_profile(DecodeProfile p) {
  for (const auto& info : kProfiles)
    if (info.profile == p) return true;
  return false;
}

bool known_format(Format f) {
  for (const auto& info : kFormats)
    if (info.format == f) return true;
  return false;
}

std::string num(uint64_t v) { return std::to_string(v); }

}  // namespace

uint64_t groups_for(Format f, uint32_t steps) {
  uint64_t n = format_info(f).steps_per_group;
  return (uint64_t(steps) + n - 1) / n;
}

uint16_t required_version(const ContainerHeader& h) { return format_info(h.format).container_version; }

std::optional<uint64_t> payload_start(uint64_t groups) {
  auto index = checked_mul(groups, kEntryBytes);
  if (!index) return std::nullopt;
  auto end = checked_add(kHeaderBytes, *index);
  return end ? checked_add(*end, kIndexChecksumBytes) : std::nullopt;
}

std::string header_problem(const ContainerHeader& h) {
  if (!known_format(h.format)) return "unknown format code " + num(uint8_t(h.format));
  if (uint8_t(h.layout) > uint8_t(Layout::VtcBricks)) return "unknown layout code " + num(uint8_t(h.layout));
  if (uint8_t(h.stage1) > uint8_t(Stage1::Lzo1x999)) return "unknown stage-1 codec code " + num(uint8_t(h.stage1));
  if (uint8_t(h.range.source_type) > uint8_t(VoxelType::F64))
    return "unknown source voxel type code " + num(uint8_t(h.range.source_type));
  if (uint8_t(h.encoding.quality) > uint8_t(Quality::Max))
    return "unknown quality code " + num(uint8_t(h.encoding.quality));
  if (!known_profile(h.encoding.profile)) return "unknown decode profile code " + num(uint8_t(h.encoding.profile));
  if (uint8_t(h.encoding.ccc) > uint8_t(CccFormula::Thesis))
    return "unknown CCC formula code " + num(uint8_t(h.encoding.ccc));
  if (h.encoding.format != h.format) return "the encoding options name another format than the header";
  bool raw = h.format == Format::Raw;
  // VTC bricks are 4x4x4 bricks of BC1/BC2 blocks: raw and ASTC payloads have no such layout.
  if (raw != (h.layout == Layout::Linear) || (is_astc(h.format) && h.layout == Layout::VtcBricks))
    return std::string("layout ") + std::string(to_string(h.layout)) + " does not fit format " +
           std::string(to_string(h.format));
  if (h.extent.x == 0 || h.extent.y == 0 || h.extent.z == 0) return "an empty extent " + h.extent.to_string();
  if (h.steps == 0) return "zero time steps";
  if (!group_bytes(h.format, h.extent)) return "the extent " + h.extent.to_string() + " overflows a 64-bit group size";
  if (!checked_product(h.extent.x, h.extent.y, h.extent.z, h.steps))
    return "the extent " + h.extent.to_string() + " times " + num(h.steps) + " steps overflows 64 bits";
  for (double s : {h.spacing.x, h.spacing.y, h.spacing.z})
    if (!std::isfinite(s) || !(s > 0)) return "a voxel spacing that is not a positive finite number";
  if (!std::isfinite(h.range.min) || !std::isfinite(h.range.max) || h.range.min > h.range.max)
    return "an invalid original value range";
  return "";
}

HeaderBytes encode_header(const ContainerHeader& h, uint64_t file_bytes) {
  HeaderBytes b{};
  std::memcpy(b.data() + kMagicAt, kMagic, 4);
  store_le16(b.data() + kVersionAt, required_version(h));
  store_le16(b.data() + kHeaderBytesAt, uint16_t(kHeaderBytes));
  b[kFormatAt] = uint8_t(h.format);
  b[kLayoutAt] = uint8_t(h.layout);
  b[kStage1At] = uint8_t(h.stage1);
  b[kSourceTypeAt] = uint8_t(h.range.source_type);
  b[kQualityAt] = uint8_t(h.encoding.quality);
  b[kProfileAt] = uint8_t(h.encoding.profile);
  b[kCccAt] = uint8_t(h.encoding.ccc);
  b[kFlagsAt] = h.encoding.even_precision ? kFlagEvenPrecision : 0;
  store_le32(b.data() + kExtentAt, h.extent.x);
  store_le32(b.data() + kExtentAt + 4, h.extent.y);
  store_le32(b.data() + kExtentAt + 8, h.extent.z);
  store_le32(b.data() + kStepsAt, h.steps);
  store_le32(b.data() + kGroupCountAt, uint32_t(groups_for(h.format, h.steps)));
  store_le32(b.data() + kEntryBytesAt, uint32_t(kEntryBytes));
  store_le_f64(b.data() + kSpacingAt, h.spacing.x);
  store_le_f64(b.data() + kSpacingAt + 8, h.spacing.y);
  store_le_f64(b.data() + kSpacingAt + 16, h.spacing.z);
  store_le_f64(b.data() + kRangeAt, h.range.min);
  store_le_f64(b.data() + kRangeAt + 8, h.range.max);
  store_le64(b.data() + kFileBytesAt, file_bytes);
  store_le64(b.data() + kHeaderChecksumAt, checksum({b.data(), kHeaderChecksumAt}));
  return b;
}

std::string decode_header(std::span<const uint8_t> bytes, DecodedHeader& out) {
  if (bytes.size() < 4 || std::memcmp(bytes.data(), kMagic, 4) != 0) return "not a PVTC container (no \"PVTC\" magic)";
  if (bytes.size() < kHeaderBytes)
    return "truncated: " + num(bytes.size()) + " bytes, shorter than the " + num(kHeaderBytes) + "-byte header";
  const uint8_t* p = bytes.data();
  uint16_t version = load_le16(p + kVersionAt);
  if (version < kMinVersion || version > kMaxVersion)
    return "unsupported container format version " + num(version) + " (this build reads versions " + num(kMinVersion) +
           " to " + num(kMaxVersion) + ")";
  if (load_le16(p + kHeaderBytesAt) != kHeaderBytes)
    return "a header size of " + num(load_le16(p + kHeaderBytesAt)) + " bytes where version 1 has " + num(kHeaderBytes);
  uint64_t want = load_le64(p + kHeaderChecksumAt), got = checksum({p, kHeaderChecksumAt});
  if (want != got) return "header checksum mismatch (the header is damaged)";

  ContainerHeader& h = out.header;
  h.format = Format(p[kFormatAt]);
  h.layout = Layout(p[kLayoutAt]);
  h.stage1 = Stage1(p[kStage1At]);
  h.range.source_type = VoxelType(p[kSourceTypeAt]);
  h.encoding.format = h.format;
  h.encoding.quality = Quality(p[kQualityAt]);
  h.encoding.profile = DecodeProfile(p[kProfileAt]);
  h.encoding.ccc = CccFormula(p[kCccAt]);
  uint8_t flags = p[kFlagsAt];
  if (flags & ~kFlagEvenPrecision) return "unknown flag bits " + num(flags) + " in the header";
  h.encoding.even_precision = (flags & kFlagEvenPrecision) != 0;
  h.extent = {load_le32(p + kExtentAt), load_le32(p + kExtentAt + 4), load_le32(p + kExtentAt + 8)};
  h.steps = load_le32(p + kStepsAt);
  h.spacing = {load_le_f64(p + kSpacingAt), load_le_f64(p + kSpacingAt + 8), load_le_f64(p + kSpacingAt + 16)};
  h.range.min = load_le_f64(p + kRangeAt);
  h.range.max = load_le_f64(p + kRangeAt + 8);
  if (std::string problem = header_problem(h); !problem.empty()) return problem;
  if (version < required_version(h))
    return "format " + std::string(to_string(h.format)) + " needs container format version " +
           num(required_version(h)) + ", the header says " + num(version);
  out.group_count = load_le32(p + kGroupCountAt);
  if (out.group_count != groups_for(h.format, h.steps))
    return "the header records " + num(out.group_count) + " groups where " + num(h.steps) + " " +
           std::string(to_string(h.format)) + " steps need " + num(groups_for(h.format, h.steps));
  if (load_le32(p + kEntryBytesAt) != kEntryBytes)
    return "index entries of " + num(load_le32(p + kEntryBytesAt)) + " bytes where version 1 has " + num(kEntryBytes);
  out.file_bytes = load_le64(p + kFileBytesAt);
  return "";
}

}  // namespace pvtc::container_layout
