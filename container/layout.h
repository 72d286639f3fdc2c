// The container's byte layout (docs/container-format.md is the prose version of this file): offsets of the
// fixed header, the index entry size, and the checksum every part of the file is covered by. The writer,
// the reader and the tests that forge damaged files all read the layout from here.
#pragma once

#include <cstdint>
#include <span>

namespace pvtc::container_layout {

inline constexpr uint8_t kMagic[4] = {'P', 'V', 'T', 'C'};
// Versions this build reads. A writer writes the lowest version that can hold the file (required_version in
// container/header_bytes.h), so a file that needs nothing new keeps version 1 and its bytes; version 2 adds
// the ASTC payload formats (codec/format.h's container_version column) and the range's origin (flags bits
// 1-2).
inline constexpr uint16_t kMinVersion = 1, kMaxVersion = 2;

// Fixed header, 96 bytes; all fields little-endian.
inline constexpr uint64_t kMagicAt = 0;            // 4 bytes "PVTC"
inline constexpr uint64_t kVersionAt = 4;          // u16
inline constexpr uint64_t kHeaderBytesAt = 6;      // u16, == kHeaderBytes
inline constexpr uint64_t kFormatAt = 8;           // u8 Format
inline constexpr uint64_t kLayoutAt = 9;           // u8 Layout
inline constexpr uint64_t kStage1At = 10;          // u8 Stage1
inline constexpr uint64_t kSourceTypeAt = 11;      // u8 VoxelType of the original data
inline constexpr uint64_t kQualityAt = 12;         // u8 Quality
inline constexpr uint64_t kProfileAt = 13;         // u8 DecodeProfile targeted by the encoder
inline constexpr uint64_t kCccAt = 14;             // u8 CccFormula
inline constexpr uint64_t kFlagsAt = 15;           // u8, bit 0: even precision; bits 1-2 (version 2): RangeOrigin
inline constexpr uint64_t kExtentAt = 16;          // 3 x u32: X, Y, Z (true size, not padded)
inline constexpr uint64_t kStepsAt = 28;           // u32 T
inline constexpr uint64_t kGroupCountAt = 32;      // u32, == group_count(format, T)
inline constexpr uint64_t kEntryBytesAt = 36;      // u32, == kEntryBytes
inline constexpr uint64_t kSpacingAt = 40;         // 3 x f64
inline constexpr uint64_t kRangeAt = 64;           // 2 x f64: min, max
inline constexpr uint64_t kFileBytesAt = 80;       // u64 length of the whole file
inline constexpr uint64_t kHeaderChecksumAt = 88;  // u64 XXH3-64 of bytes [0, 88)
inline constexpr uint64_t kHeaderBytes = 96;

inline constexpr uint8_t kFlagEvenPrecision = 1;
inline constexpr uint8_t kFlagRangeOriginShift = 1, kFlagRangeOriginMask = 0x06;  // bits 1-2; bits 3-7 must be 0

// The index starts at kHeaderBytes: group_count entries, then the XXH3-64 of all entry bytes.
inline constexpr uint64_t kEntryBytes = 32;  // u64 offset, u64 stored size, u64 decoded size, u64 checksum
inline constexpr uint64_t kEntryOffsetAt = 0, kEntryStoredAt = 8, kEntryDecodedAt = 16, kEntryChecksumAt = 24;
inline constexpr uint64_t kIndexChecksumBytes = 8;

// Payloads follow the index checksum, in group order, back to back, up to the end of the file, so that
// every byte of the file lies inside exactly one checksummed range.

// XXH3-64 (libxxhash), the one checksum of the format.
uint64_t checksum(std::span<const uint8_t> bytes);

}  // namespace pvtc::container_layout
