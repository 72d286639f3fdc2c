// ContainerWriter: header and index space reserved first, payloads streamed after it one group at a time,
// then the header and index written in place and the file committed (util/atomic_file.h).
#include <stdexcept>
#include <string>
#include <vector>

#include "container/container.h"
#include "container/header_bytes.h"
#include "container/stage1.h"
#include "util/atomic_file.h"
#include "util/checked.h"
#include "util/endian.h"

namespace pvtc {

namespace cl = container_layout;

struct ContainerWriter::Impl {
  AtomicFile file;
  ContainerHeader header;
  uint64_t groups = 0;
  uint64_t group_size = 0;
  uint64_t payload_start = 0;
  std::vector<GroupEntry> entries;
  Impl(const std::filesystem::path& path, const ContainerHeader& h) : file(path), header(h) {}
};

ContainerWriter::ContainerWriter(const std::filesystem::path& path, const ContainerHeader& header) {
  ContainerHeader h = header;
  h.encoding.format = h.format;
  if (std::string problem = cl::header_problem(h); !problem.empty())
    throw std::invalid_argument(path.string() + ": cannot write a container with " + problem);
  uint64_t groups = cl::groups_for(h.format, h.steps);
  auto start = cl::payload_start(groups);
  if (!start)
    throw std::invalid_argument(path.string() + ": the index of " + std::to_string(groups) + " groups overflows");
  impl_ = std::make_unique<Impl>(path, h);
  impl_->groups = groups;
  impl_->group_size = *group_bytes(h.format, h.extent);
  impl_->payload_start = *start;
  impl_->entries.reserve(groups);
  // Header and index are written last, over this reserved space, once the payload sizes are known.
  impl_->file.pwrite(0, std::vector<uint8_t>(*start, 0));
}

ContainerWriter::~ContainerWriter() = default;

uint32_t ContainerWriter::groups_added() const { return uint32_t(impl_->entries.size()); }

void ContainerWriter::add_group(std::span<const uint8_t> payload) {
  if (payload.size() != impl_->group_size)
    throw std::invalid_argument("a group payload of " + std::to_string(payload.size()) + " bytes where " +
                                std::to_string(impl_->group_size) + " are expected");
  std::vector<uint8_t> stored = stage1_compress(impl_->header.stage1, payload);
  add_stored(stored, payload.size());
}

void ContainerWriter::add_stored(std::span<const uint8_t> stored, uint64_t decoded_size) {
  Impl& w = *impl_;
  if (decoded_size != w.group_size)
    throw std::invalid_argument("a group of " + std::to_string(decoded_size) + " decoded bytes where " +
                                std::to_string(w.group_size) + " are expected");
  if (w.entries.size() >= w.groups)
    throw std::invalid_argument("more than the " + std::to_string(w.groups) + " groups the header announces");
  GroupEntry e;
  e.offset = w.file.size();
  e.stored_size = stored.size();
  e.decoded_size = decoded_size;
  e.checksum = cl::checksum(stored);
  w.file.write(stored);
  w.entries.push_back(e);
}

void ContainerWriter::commit() {
  Impl& w = *impl_;
  if (w.entries.size() != w.groups)
    throw std::invalid_argument(w.file.target().string() + ": " + std::to_string(w.entries.size()) +
                                " groups were added where the header announces " + std::to_string(w.groups));
  std::vector<uint8_t> index(w.payload_start - cl::kHeaderBytes);
  for (size_t g = 0; g < w.entries.size(); ++g) {
    uint8_t* p = index.data() + g * cl::kEntryBytes;
    store_le64(p + cl::kEntryOffsetAt, w.entries[g].offset);
    store_le64(p + cl::kEntryStoredAt, w.entries[g].stored_size);
    store_le64(p + cl::kEntryDecodedAt, w.entries[g].decoded_size);
    store_le64(p + cl::kEntryChecksumAt, w.entries[g].checksum);
  }
  uint64_t entry_bytes = index.size() - cl::kIndexChecksumBytes;
  store_le64(index.data() + entry_bytes, cl::checksum({index.data(), entry_bytes}));
  cl::HeaderBytes header = cl::encode_header(w.header, w.file.size());
  w.file.pwrite(0, header);
  w.file.pwrite(cl::kHeaderBytes, index);
  w.file.commit();
}

}  // namespace pvtc
