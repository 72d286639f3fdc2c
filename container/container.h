// The container file (SPEC §5): one animation in one format, each group's payload optionally compressed
// by LZO, with an index for seeking and a checksum per group verified on every read. The byte layout is
// documented in docs/container-format.md. The container does not interpret payloads: a group is bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "codec/format.h"
#include "codec/group_codec.h"
#include "codec/volume.h"

namespace pvtc {

// Stage-1 (CPU, lossless) codec applied to each group payload.
enum class Stage1 : uint8_t { None = 0, Lzo1x1 = 1, Lzo1x999 = 2 };
// The names in files and reports, and the effort words of `pvtc encode --lzo` and pvtc.encode(lzo=).
inline constexpr NameEntry<Stage1> kStage1Names[] = {
    {Stage1::None, "none"}, {Stage1::Lzo1x1, "lzo1x-1"}, {Stage1::Lzo1x999, "lzo1x-999"}};
inline constexpr NameEntry<Stage1> kStage1Efforts[] = {
    {Stage1::None, "none"}, {Stage1::Lzo1x1, "fast"}, {Stage1::Lzo1x999, "best"}};
std::string_view to_string(Stage1 s);                       // by kStage1Names
std::optional<Stage1> parse_stage1(std::string_view name);  // either table's names

// Where the header's 8-bit range came from (flags bits 1-2; `pvtc info` says which). Data: from the voxels
// (a range pass, or 8-bit codes kept as they are), what every version-1 file means; Given: the caller's
// (`pvtc encode --range LO:HI`); Metadata: the input file's own statement of it (valid_range, actual_range
// and the like). Any but Data needs container format version 2. The container's own words: io's
// RangeSource maps to it in request/ (container/ does not know io/).
enum class RangeOrigin : uint8_t { Data = 0, Given = 1, Metadata = 2 };
inline constexpr NameEntry<RangeOrigin> kRangeOriginNames[] = {
    {RangeOrigin::Data, "data"}, {RangeOrigin::Given, "given"}, {RangeOrigin::Metadata, "metadata"}};
std::string_view to_string(RangeOrigin o);  // by kRangeOriginNames

struct ContainerHeader {
  Format format = Format::Raw;
  Layout layout = Layout::Linear;
  Stage1 stage1 = Stage1::None;
  Extent3 extent;  // true size (not padded)
  Spacing3 spacing;
  uint32_t steps = 0;  // real steps T; groups = group_count(format, steps)
  ValueRange range;    // original value range (SPEC §1)
  RangeOrigin range_origin = RangeOrigin::Data;
  // How the payloads were encoded (recorded so decoders apply the matching CCC formula).
  EncodeOptions encoding;
};

struct GroupEntry {
  uint64_t offset = 0;        // from the start of the file
  uint64_t stored_size = 0;   // bytes on disk (after stage 1)
  uint64_t decoded_size = 0;  // bytes after stage-1 decompression == group_bytes(format, extent)
  uint64_t checksum = 0;      // of the stored bytes
};

// "group 4 (steps 12-14)": how errors and reports name a group.
std::string describe_group(const ContainerHeader& h, uint32_t group);

class ContainerWriter {
 public:
  // Nothing appears under `path` until commit(); an earlier file of that name stays intact until then.
  ContainerWriter(const std::filesystem::path& path, const ContainerHeader& header);
  ~ContainerWriter();
  // Groups in order, each of group_bytes(format, extent) bytes; compressed by the header's stage 1.
  void add_group(std::span<const uint8_t> payload);
  // A group already through stage 1 (stage1_compress() in container/stage1.h), e.g. compressed on another
  // thread; decoded_size must be group_bytes(format, extent).
  void add_stored(std::span<const uint8_t> stored, uint64_t decoded_size);
  uint32_t groups_added() const;
  void commit();  // throws unless exactly group_count(format, steps) groups were added

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A caller's buffers for ContainerReader::read_group_into(), kept between calls so that reading group after
// group reuses their memory instead of allocating (and faulting in, page by page) a new one each time.
struct GroupBuffers {
  std::vector<uint8_t> stored, payload;
};

// How a reader reads the groups' stored bytes. Cached: through the OS page cache. Direct: with O_DIRECT,
// whole aligned blocks straight from the disk into an aligned buffer; the page cache is neither filled
// nor consulted, so every read is a cold read of just the bytes asked for (SPEC §10's other cold-cache
// method, and what a player streaming more than memory needs so as not to evict everything else). The
// header and the index are read through the cache either way.
enum class IoMode : uint8_t { Cached = 0, Direct = 1 };
std::string_view to_string(IoMode m);  // "cached", "direct"

// A group's decoded payload from ContainerReader::load_group(), held the cheapest way there is: without
// stage 1 and with cached reads, the file's pages mapped read-only in one call (mmap with MAP_POPULATE: no
// copy, and no fault per 4 KiB page of fresh memory, which cost a one-shot render of a 256³ group about
// 10 ms); else a buffer as read_group() returns. Move-only; the bytes live as long as it does. A mapping
// shares the file's fate: another process truncating the file while it is held makes reading the lost
// pages fault (SIGBUS), so the player, which keeps files open for long, reads with pread instead.
class GroupBytes {
 public:
  GroupBytes() = default;
  explicit GroupBytes(std::vector<uint8_t> owned);
  GroupBytes(GroupBytes&& o) noexcept;
  GroupBytes& operator=(GroupBytes&& o) noexcept;
  ~GroupBytes();

  std::span<const uint8_t> bytes() const { return bytes_; }
  bool mapped() const { return map_ != nullptr; }

 private:
  friend class ContainerReader;
  void release();
  std::vector<uint8_t> owned_;
  void* map_ = nullptr;
  size_t map_bytes_ = 0;
  std::span<const uint8_t> bytes_;
};

class ContainerReader {
 public:
  // Validates the header and the index against the file's length; throws FileError naming the problem.
  // With IoMode::Direct, UnsupportedError where the file system does not do direct reads (tmpfs before
  // Linux 6.6).
  static ContainerReader open(const std::filesystem::path& path, IoMode io = IoMode::Cached);
  ContainerReader(ContainerReader&&) noexcept;
  ContainerReader& operator=(ContainerReader&&) noexcept;
  ~ContainerReader();

  const ContainerHeader& header() const;
  const std::filesystem::path& path() const;
  uint32_t group_count() const;
  const GroupEntry& entry(uint32_t group) const;
  uint64_t file_size() const;
  IoMode io() const;
  // The largest buffer read_stored_into() resizes to, over every group (direct reads' alignment included).
  uint64_t read_buffer_bytes() const;

  // The stored bytes of a group, checksum verified (FileError naming the group on mismatch).
  std::vector<uint8_t> read_stored(uint32_t group) const;
  // The same into `buffer`, grown as needed, returning where in it the stored bytes lie: all of it when
  // cached; with IoMode::Direct a span inside it (the read covers whole aligned blocks). A caller that
  // recycles its buffers (the player) keeps their memory instead of allocating and faulting in a new one
  // per group.
  std::span<const uint8_t> read_stored_into(uint32_t group, std::vector<uint8_t>& buffer) const;
  // The decoded payload of a group: read, verified, stage-1 decompressed (safe decoder), size checked.
  std::vector<uint8_t> read_group(uint32_t group) const;
  // The same into `b` (grown as needed), returning where the payload lies: without stage 1 the stored bytes
  // as read into b.stored (no copy), else b.payload, which stage 1 decompresses straight into.
  std::span<const uint8_t> read_group_into(uint32_t group, GroupBuffers& b) const;
  // The same bytes as read_group(), mapped from the file where that is possible (GroupBytes): for a
  // command that reads a group once.
  GroupBytes load_group(uint32_t group) const;

 private:
  struct Impl;
  explicit ContainerReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pvtc
