// ContainerReader: every field is validated before use, in file order (magic, version, header checksum,
// header fields, file length, index checksum, index entries), so that the first problem found is reported.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "container/container.h"
#include "container/header_bytes.h"
#include "container/stage1.h"
#include "util/checked.h"
#include "util/endian.h"
#include "util/error.h"

namespace pvtc {

namespace cl = container_layout;

std::string describe_group(const ContainerHeader& h, uint32_t group) {
  uint32_t n = format_info(h.format).steps_per_group;
  uint32_t first = group_step(h.format, group, 0, h.steps), last = group_step(h.format, group, n - 1, h.steps);
  std::string s = "group " + std::to_string(group);
  if (first == last) return s + " (step " + std::to_string(first) + ")";
  return s + " (steps " + std::to_string(first) + "-" + std::to_string(last) + ")";
}

std::string_view to_string(IoMode m) { return m == IoMode::Direct ? "direct" : "cached"; }

struct ContainerReader::Impl {
  std::filesystem::path path;
  int fd = -1;
  int direct_fd = -1;         // IoMode::Direct: the same file opened with O_DIRECT
  uint64_t offset_align = 1;  // Direct: what file offsets and lengths must be multiples of
  uint64_t memory_align = 1;  // Direct: what the buffer's address must be a multiple of
  uint64_t size = 0;
  ContainerHeader header;
  std::vector<GroupEntry> entries;

  ~Impl() {
    if (fd >= 0) ::close(fd);
    if (direct_fd >= 0) ::close(direct_fd);
  }

  [[noreturn]] void unsupported() const {
    throw UnsupportedError(path.string() + ": direct reads (O_DIRECT) are not supported by the file system it is on");
  }

  // Opens direct_fd and learns the alignments from statx (STATX_DIOALIGN, Linux 6.1); a kernel or file
  // system that does not report them gets 4096, which covers every common block size.
  void open_direct() {
    struct statx sx {};
    if (::statx(fd, "", AT_EMPTY_PATH, STATX_DIOALIGN, &sx) == 0 && (sx.stx_mask & STATX_DIOALIGN)) {
      if (sx.stx_dio_offset_align == 0) unsupported();
      offset_align = sx.stx_dio_offset_align;
      memory_align = sx.stx_dio_mem_align;
    } else {
      offset_align = memory_align = 4096;
    }
    direct_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_DIRECT);
    if (direct_fd < 0 && errno == EINVAL) unsupported();
    if (direct_fd < 0) fail(std::string("cannot open for direct reads: ") + std::strerror(errno));
  }

  [[noreturn]] void fail(const std::string& problem) const { throw FileError(path, problem); }
  // The stored bytes of group entry `e` (read or mapped) against its checksum; `what` names the group.
  void verify(const GroupEntry& e, std::span<const uint8_t> stored, const std::string& what) const {
    if (cl::checksum(stored) != e.checksum) fail(what + ": checksum mismatch (its stored bytes are damaged)");
  }

  // Exactly n bytes at offset, or a FileError saying what happened.
  void read_at(uint64_t offset, uint8_t* dst, uint64_t n, const std::string& what) const {
    while (n > 0) {
      ssize_t r = ::pread(fd, dst, n, off_t(offset));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) fail("cannot read " + what + ": " + std::strerror(errno));
      if (r == 0) fail("cannot read " + what + ": the file ended early (was it truncated while open?)");
      dst += r;
      offset += uint64_t(r);
      n -= uint64_t(r);
    }
  }

  // The n bytes at offset through direct_fd: the aligned blocks around them are read into `buffer`
  // (grown to hold them and the slack that aligns its address); returns where the n bytes lie. The last
  // block may run past the end of the file, where the kernel's short read is expected.
  std::span<const uint8_t> read_direct(uint64_t offset, uint64_t n, std::vector<uint8_t>& buffer,
                                       const std::string& what) const {
    const uint64_t first = offset / offset_align * offset_align;
    const uint64_t last = (offset + n + offset_align - 1) / offset_align * offset_align;
    buffer.resize(last - first + memory_align);
    const uint64_t at = (memory_align - reinterpret_cast<uintptr_t>(buffer.data()) % memory_align) % memory_align;
    uint8_t* dst = buffer.data() + at;
    const uint64_t need = offset + n - first;
    for (uint64_t got = 0; got < need;) {
      ssize_t r = ::pread(direct_fd, dst + got, last - first - got, off_t(first + got));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) fail("cannot read " + what + " (direct): " + std::strerror(errno));
      got += uint64_t(r);
      // The kernel stops a direct read short only at the end of the file, so short of `need` it ended early.
      if (r == 0 || (got < need && got % offset_align != 0))
        fail("cannot read " + what + ": the file ended early (was it truncated while open?)");
    }
    return {dst + (offset - first), n};
  }
};

ContainerReader::ContainerReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ContainerReader::ContainerReader(ContainerReader&&) noexcept = default;
ContainerReader& ContainerReader::operator=(ContainerReader&&) noexcept = default;
ContainerReader::~ContainerReader() = default;

ContainerReader ContainerReader::open(const std::filesystem::path& path, IoMode io) {
  auto r = std::make_unique<Impl>();
  r->path = path;
  r->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (r->fd < 0) r->fail(std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(r->fd, &st) != 0) r->fail(std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) r->fail("not a regular file");
  r->size = uint64_t(st.st_size);

  std::vector<uint8_t> head(std::min<uint64_t>(r->size, cl::kHeaderBytes));
  r->read_at(0, head.data(), head.size(), "the header");
  cl::DecodedHeader dh;
  if (std::string problem = cl::decode_header(head, dh); !problem.empty()) r->fail(problem);
  r->header = dh.header;
  const ContainerHeader& h = r->header;

  if (r->size < dh.file_bytes)
    r->fail("truncated: the file has " + std::to_string(r->size) + " bytes, its header records " +
            std::to_string(dh.file_bytes));
  if (r->size > dh.file_bytes)
    r->fail(std::to_string(r->size - dh.file_bytes) + " bytes follow the end of the container its header records (" +
            std::to_string(dh.file_bytes) + " bytes)");
  auto start = cl::payload_start(dh.group_count);
  if (!start || *start > r->size)
    r->fail("truncated: the index of " + std::to_string(dh.group_count) + " groups does not fit in the file's " +
            std::to_string(r->size) + " bytes");

  std::vector<uint8_t> index(*start - cl::kHeaderBytes);
  r->read_at(cl::kHeaderBytes, index.data(), index.size(), "the group index");
  uint64_t entry_bytes = index.size() - cl::kIndexChecksumBytes;
  if (load_le64(index.data() + entry_bytes) != cl::checksum({index.data(), entry_bytes}))
    r->fail("group index checksum mismatch (the index is damaged)");

  uint64_t group_size = *group_bytes(h.format, h.extent);
  uint64_t expected_offset = *start;
  r->entries.resize(dh.group_count);
  for (uint32_t g = 0; g < dh.group_count; ++g) {
    const uint8_t* p = index.data() + uint64_t(g) * cl::kEntryBytes;
    GroupEntry& e = r->entries[g];
    e.offset = load_le64(p + cl::kEntryOffsetAt);
    e.stored_size = load_le64(p + cl::kEntryStoredAt);
    e.decoded_size = load_le64(p + cl::kEntryDecodedAt);
    e.checksum = load_le64(p + cl::kEntryChecksumAt);
    std::string name = describe_group(h, g) + ": ";
    if (e.decoded_size != group_size)
      r->fail(name + "the index records " + std::to_string(e.decoded_size) + " decoded bytes where a " +
              std::string(to_string(h.format)) + " group of " + h.extent.to_string() + " has " +
              std::to_string(group_size));
    if (h.stage1 == Stage1::None && e.stored_size != e.decoded_size)
      r->fail(name + "an uncompressed group stored in " + std::to_string(e.stored_size) + " bytes where it has " +
              std::to_string(e.decoded_size));
    // LZO1X writes at most 255 bytes per stream byte (a run-length byte of a match), so a larger claim is
    // a lie that would otherwise size read_group()'s output buffer (seen while writing fuzz/container_fuzz).
    if (h.stage1 != Stage1::None && e.decoded_size / 256 > e.stored_size)
      r->fail(name + "the index records " + std::to_string(e.decoded_size) + " decoded bytes from " +
              std::to_string(e.stored_size) + " stored bytes, more than LZO1X can expand to (255 per byte)");
    auto end = checked_add(e.offset, e.stored_size);
    if (!end || *end > r->size)
      r->fail(name + "its stored bytes (offset " + std::to_string(e.offset) + ", " + std::to_string(e.stored_size) +
              " bytes) extend past the end of the file (" + std::to_string(r->size) + " bytes)");
    if (e.offset < *start)
      r->fail(name + "its stored bytes (offset " + std::to_string(e.offset) + ") overlap the header or the index");
    if (e.offset != expected_offset)
      r->fail(name + "its stored bytes start at offset " + std::to_string(e.offset) +
              " instead of directly after the previous group's (" + std::to_string(expected_offset) + ")");
    expected_offset = *end;
  }
  if (expected_offset != r->size)
    r->fail(std::to_string(r->size - expected_offset) + " bytes after the last group are not part of any group");
  if (io == IoMode::Direct) r->open_direct();
  return ContainerReader(std::move(r));
}

const ContainerHeader& ContainerReader::header() const { return impl_->header; }
const std::filesystem::path& ContainerReader::path() const { return impl_->path; }
uint32_t ContainerReader::group_count() const { return uint32_t(impl_->entries.size()); }
uint64_t ContainerReader::file_size() const { return impl_->size; }
IoMode ContainerReader::io() const { return impl_->direct_fd >= 0 ? IoMode::Direct : IoMode::Cached; }

uint64_t ContainerReader::read_buffer_bytes() const {
  uint64_t most = 0;
  for (const GroupEntry& e : impl_->entries) most = std::max(most, e.stored_size);
  if (impl_->direct_fd < 0) return most;
  // read_direct's span: from the block holding the first byte to the end of the block holding the last.
  const uint64_t a = impl_->offset_align;
  return (most + 2 * (a - 1)) / a * a + impl_->memory_align;
}

const GroupEntry& ContainerReader::entry(uint32_t group) const {
  if (group >= impl_->entries.size())
    throw std::out_of_range("group " + std::to_string(group) + " of a container with " +
                            std::to_string(impl_->entries.size()) + " groups");
  return impl_->entries[group];
}

std::vector<uint8_t> ContainerReader::read_stored(uint32_t group) const {
  std::vector<uint8_t> buffer;
  const std::span<const uint8_t> bytes = read_stored_into(group, buffer);
  if (bytes.size() == buffer.size()) return buffer;
  return {bytes.begin(), bytes.end()};
}

std::span<const uint8_t> ContainerReader::read_stored_into(uint32_t group, std::vector<uint8_t>& buffer) const {
  const GroupEntry& e = entry(group);
  const std::string what = describe_group(impl_->header, group);
  std::span<const uint8_t> bytes;
  if (impl_->direct_fd >= 0) {
    bytes = impl_->read_direct(e.offset, e.stored_size, buffer, what);
  } else {
    buffer.resize(e.stored_size);
    impl_->read_at(e.offset, buffer.data(), buffer.size(), what);
    bytes = buffer;
  }
  impl_->verify(e, bytes, what);
  return bytes;
}

std::vector<uint8_t> ContainerReader::read_group(uint32_t group) const {
  std::vector<uint8_t> stored = read_stored(group);
  const GroupEntry& e = impl_->entries[group];
  if (impl_->header.stage1 == Stage1::None) return stored;  // sizes were checked when the index was read
  try {
    return stage1_decompress(impl_->header.stage1, stored, e.decoded_size);
  } catch (const Stage1Error& err) {
    impl_->fail(describe_group(impl_->header, group) + ": " + err.what());
  }
}

std::span<const uint8_t> ContainerReader::read_group_into(uint32_t group, GroupBuffers& b) const {
  const std::span<const uint8_t> stored = read_stored_into(group, b.stored);
  if (impl_->header.stage1 == Stage1::None) return stored;  // sizes were checked when the index was read
  try {
    stage1_decompress_into(impl_->header.stage1, stored, impl_->entries[group].decoded_size, b.payload);
  } catch (const Stage1Error& err) {
    impl_->fail(describe_group(impl_->header, group) + ": " + err.what());
  }
  return b.payload;
}

GroupBytes::GroupBytes(std::vector<uint8_t> owned) : owned_(std::move(owned)), bytes_(owned_) {}

GroupBytes::GroupBytes(GroupBytes&& o) noexcept { *this = std::move(o); }

GroupBytes& GroupBytes::operator=(GroupBytes&& o) noexcept {
  if (this == &o) return *this;
  release();
  const bool owned = o.map_ == nullptr;
  owned_ = std::move(o.owned_);
  map_ = std::exchange(o.map_, nullptr);
  map_bytes_ = std::exchange(o.map_bytes_, 0);
  bytes_ = owned ? std::span<const uint8_t>(owned_) : o.bytes_;
  o.bytes_ = {};
  return *this;
}

GroupBytes::~GroupBytes() { release(); }

void GroupBytes::release() {
  if (map_) ::munmap(map_, map_bytes_);
  map_ = nullptr;
  map_bytes_ = 0;
  owned_.clear();
  bytes_ = {};
}

GroupBytes ContainerReader::load_group(uint32_t group) const {
  const GroupEntry& e = entry(group);
  if (impl_->header.stage1 != Stage1::None || impl_->direct_fd >= 0 || e.stored_size == 0)
    return GroupBytes(read_group(group));
  const uint64_t page = uint64_t(::sysconf(_SC_PAGESIZE));
  const uint64_t first = e.offset / page * page;
  const size_t bytes = size_t(e.offset + e.stored_size - first);
  void* map = ::mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_POPULATE, impl_->fd, off_t(first));
  if (map == MAP_FAILED) return GroupBytes(read_group(group));  // a file system that cannot map: read it
  GroupBytes g;
  g.map_ = map;
  g.map_bytes_ = bytes;
  g.bytes_ = {static_cast<const uint8_t*>(map) + (e.offset - first), size_t(e.stored_size)};
  impl_->verify(e, g.bytes_, describe_group(impl_->header, group));
  return g;
}

}  // namespace pvtc
