// ContainerReader: every field is validated before use, in file order (magic, version, header checksum,
// header fields, file length, index checksum, index entries), so that the first problem found is reported.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

struct ContainerReader::Impl {
  std::filesystem::path path;
  int fd = -1;
  uint64_t size = 0;
  ContainerHeader header;
  std::vector<GroupEntry> entries;

  ~Impl() {
    if (fd >= 0) ::close(fd);
  }

  [[noreturn]] void fail(const std::string& problem) const { throw FileError(path, problem); }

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
};

ContainerReader::ContainerReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ContainerReader::ContainerReader(ContainerReader&&) noexcept = default;
ContainerReader& ContainerReader::operator=(ContainerReader&&) noexcept = default;
ContainerReader::~ContainerReader() = default;

ContainerReader ContainerReader::open(const std::filesystem::path& path) {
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
  return ContainerReader(std::move(r));
}

const ContainerHeader& ContainerReader::header() const { return impl_->header; }
const std::filesystem::path& ContainerReader::path() const { return impl_->path; }
uint32_t ContainerReader::group_count() const { return uint32_t(impl_->entries.size()); }
uint64_t ContainerReader::file_size() const { return impl_->size; }

const GroupEntry& ContainerReader::entry(uint32_t group) const {
  if (group >= impl_->entries.size())
    throw std::out_of_range("group " + std::to_string(group) + " of a container with " +
                            std::to_string(impl_->entries.size()) + " groups");
  return impl_->entries[group];
}

std::vector<uint8_t> ContainerReader::read_stored(uint32_t group) const {
  std::vector<uint8_t> bytes;
  read_stored_into(group, bytes);
  return bytes;
}

void ContainerReader::read_stored_into(uint32_t group, std::vector<uint8_t>& bytes) const {
  const GroupEntry& e = entry(group);
  bytes.resize(e.stored_size);
  impl_->read_at(e.offset, bytes.data(), bytes.size(), describe_group(impl_->header, group));
  if (cl::checksum(bytes) != e.checksum)
    impl_->fail(describe_group(impl_->header, group) + ": checksum mismatch (its stored bytes are damaged)");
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

}  // namespace pvtc
