// Part files (docs/container-format.md, "Part files"), little-endian:
//   "PVTCPRT1"; u32 part, parts, first group, group count; the container's 96-byte header (file size 0);
//   u32 length and the input's id; per group: u64 stored size, u64 decoded size, u64 checksum (the
//   container's, of the stored bytes), the stored bytes; "PVTCEND1".
// Nothing in a part is trusted before it is checked against the file's size: a part is a file from another
// machine.
#include "container/part.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include "container/header_bytes.h"
#include "util/atomic_file.h"
#include "util/checked.h"
#include "util/endian.h"
#include "util/error.h"

namespace pvtc {

namespace cl = container_layout;

namespace {

constexpr char kMagic[8] = {'P', 'V', 'T', 'C', 'P', 'R', 'T', '1'};
constexpr char kEnd[8] = {'P', 'V', 'T', 'C', 'E', 'N', 'D', '1'};
constexpr uint64_t kFixedBytes = 8 + 4 * 4 + cl::kHeaderBytes + 4;  // up to the input id
constexpr uint64_t kEntryBytes = 3 * 8;
constexpr uint32_t kMaxInputId = 4096;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

void read_exact(std::FILE* f, const std::filesystem::path& path, void* out, size_t n, const char* what) {
  if (std::fread(out, 1, n, f) != n)
    throw FileError(path, std::string("is not a whole part file: it ends in its ") + what);
}

void seek(std::FILE* f, const std::filesystem::path& path, uint64_t at) {
  if (fseeko(f, off_t(at), SEEK_SET) != 0) throw FileError(path, std::string("cannot seek: ") + std::strerror(errno));
}

std::string part_name(PartSpec p) { return "part " + std::to_string(p.part) + " of " + std::to_string(p.parts); }

// A group's entry as read, and where its stored bytes are.
struct Entry {
  uint64_t stored = 0, decoded = 0, checksum = 0, offset = 0;
};

// Reads and checks the fixed fields, the input id and every entry (sizes against the file's); the entries
// out if asked for.
PartInfo read_info(const std::filesystem::path& path, std::vector<Entry>* entries) {
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "cannot read: " + ec.message());
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  if (size < kFixedBytes + sizeof kEnd) throw FileError(path, "is not a part file: it is too short");
  uint8_t fixed[kFixedBytes];
  read_exact(f.get(), path, fixed, sizeof fixed, "header");
  if (std::memcmp(fixed, kMagic, sizeof kMagic) != 0)
    throw FileError(path, "is not a part file of pvtc encode --part (no \"PVTCPRT1\" at its start)");
  PartInfo info;
  info.path = path;
  info.part = {load_le32(fixed + 8), load_le32(fixed + 12)};
  info.first_group = load_le32(fixed + 16);
  info.group_count = load_le32(fixed + 20);
  if (info.part.parts == 0 || info.part.part == 0 || info.part.part > info.part.parts)
    throw FileError(path, "names itself " + part_name(info.part) + ", which is no part");
  cl::DecodedHeader decoded;
  if (std::string problem = cl::decode_header({fixed + 24, cl::kHeaderBytes}, decoded); !problem.empty())
    throw FileError(path, "holds a container header that is not valid: " + problem);
  info.header = decoded.header;
  const uint32_t id_length = load_le32(fixed + 24 + cl::kHeaderBytes);
  if (id_length > kMaxInputId || kFixedBytes + id_length + sizeof kEnd > size)
    throw FileError(path,
                    "is not a whole part file: its input id of " + std::to_string(id_length) + " bytes does not fit");
  info.input_id.resize(id_length);
  read_exact(f.get(), path, info.input_id.data(), id_length, "input id");
  const uint64_t groups = cl::groups_for(info.header.format, info.header.steps);
  if (uint64_t(info.first_group) + info.group_count > groups)
    throw FileError(path, "holds groups " + std::to_string(info.first_group) + ".." +
                              std::to_string(uint64_t(info.first_group) + info.group_count) + " of a container of " +
                              std::to_string(groups));
  const uint64_t decoded_size = *group_bytes(info.header.format, info.header.extent);
  uint64_t at = kFixedBytes + id_length;
  for (uint32_t g = 0; g < info.group_count; ++g) {
    uint8_t e[kEntryBytes];
    if (at + kEntryBytes + sizeof kEnd > size) throw FileError(path, "is not a whole part file: it ends in a group");
    seek(f.get(), path, at);
    read_exact(f.get(), path, e, sizeof e, "group entries");
    Entry entry{load_le64(e), load_le64(e + 8), load_le64(e + 16), at + kEntryBytes};
    if (entry.decoded != decoded_size)
      throw FileError(path, "group " + std::to_string(info.first_group + g) + " decodes to " +
                                std::to_string(entry.decoded) + " bytes where " + std::to_string(decoded_size) +
                                " are expected");
    const auto next = checked_add(entry.offset, entry.stored);
    if (!next || *next + sizeof kEnd > size)
      throw FileError(path, "is not a whole part file: group " + std::to_string(info.first_group + g) +
                                " claims more bytes than the file holds");
    at = *next;
    if (entries) entries->push_back(entry);
  }
  char end[sizeof kEnd];
  seek(f.get(), path, at);
  read_exact(f.get(), path, end, sizeof end, "end mark");
  if (std::memcmp(end, kEnd, sizeof kEnd) != 0 || at + sizeof kEnd != size)
    throw FileError(path, "is not a whole part file: no end mark where its groups end");
  return info;
}

}  // namespace

std::optional<PartSpec> parse_part(std::string_view text) {
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  auto number = [](std::string_view s) -> std::optional<uint32_t> {
    if (s.empty() || s.size() > 9) return std::nullopt;
    uint32_t v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return std::nullopt;
      v = v * 10 + uint32_t(c - '0');
    }
    return v;
  };
  const auto k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!k || !n || *k == 0 || *k > *n) return std::nullopt;
  return PartSpec{*k, *n};
}

std::pair<uint32_t, uint32_t> part_groups(uint64_t groups, PartSpec p) {
  return {uint32_t(groups * (p.part - 1) / p.parts), uint32_t(groups * p.part / p.parts)};
}

struct PartWriter::Impl {
  AtomicFile file;
  uint64_t decoded_size = 0;
  uint32_t expected = 0, added = 0;
  explicit Impl(const std::filesystem::path& p) : file(p) {}
};

PartWriter::PartWriter(const std::filesystem::path& path, const ContainerHeader& header, PartSpec part,
                       uint32_t first_group, uint32_t group_count, const std::string& input_id)
    : impl_(std::make_unique<Impl>(path)) {
  if (std::string problem = cl::header_problem(header); !problem.empty())
    throw std::invalid_argument("a part of a container whose header is not valid: " + problem);
  if (input_id.size() > kMaxInputId) throw std::invalid_argument("the input id is too long");
  impl_->decoded_size = *group_bytes(header.format, header.extent);
  impl_->expected = group_count;
  uint8_t fixed[kFixedBytes];
  std::memcpy(fixed, kMagic, sizeof kMagic);
  store_le32(fixed + 8, part.part);
  store_le32(fixed + 12, part.parts);
  store_le32(fixed + 16, first_group);
  store_le32(fixed + 20, group_count);
  const cl::HeaderBytes h = cl::encode_header(header, 0);
  std::memcpy(fixed + 24, h.data(), h.size());
  store_le32(fixed + 24 + cl::kHeaderBytes, uint32_t(input_id.size()));
  impl_->file.write(fixed, sizeof fixed);
  impl_->file.write(input_id.data(), input_id.size());
}

PartWriter::~PartWriter() = default;

void PartWriter::add_stored(std::span<const uint8_t> stored, uint64_t decoded_size) {
  Impl& w = *impl_;
  if (decoded_size != w.decoded_size || w.added == w.expected)
    throw std::invalid_argument("PartWriter: a group the part does not hold");
  uint8_t e[kEntryBytes];
  store_le64(e, stored.size());
  store_le64(e + 8, decoded_size);
  store_le64(e + 16, cl::checksum(stored));
  w.file.write(e, sizeof e);
  w.file.write(stored);
  ++w.added;
}

void PartWriter::commit() {
  Impl& w = *impl_;
  if (w.added != w.expected)
    throw std::invalid_argument("PartWriter: " + std::to_string(w.added) + " groups added of " +
                                std::to_string(w.expected));
  w.file.write(kEnd, sizeof kEnd);
  w.file.commit();
}

PartInfo read_part_info(const std::filesystem::path& path) { return read_info(path, nullptr); }

void merge_parts(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out,
                 const Progress& progress) {
  if (parts.empty()) throw UsageError("no parts to merge");
  std::vector<PartInfo> infos;
  std::vector<std::vector<Entry>> entries(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) infos.push_back(read_info(parts[i], &entries[i]));
  const PartInfo& first = infos[0];
  const cl::HeaderBytes header = cl::encode_header(first.header, 0);
  std::map<uint32_t, size_t> by_part;  // part number -> index in infos
  for (size_t i = 0; i < infos.size(); ++i) {
    const PartInfo& p = infos[i];
    const std::string name = p.path.string();
    if (p.input_id != first.input_id)
      throw UsageError(name + " is a part of another input (" + p.input_id + ") than " + first.path.string() + " (" +
                       first.input_id + ")");
    if (cl::encode_header(p.header, 0) != header)
      throw UsageError(name + " is a part of an encode with other settings than " + first.path.string() +
                       " (format, options, stage 1, size, steps, range or its origin differ)");
    if (p.part.parts != first.part.parts)
      throw UsageError(name + " is " + part_name(p.part) + ", " + first.path.string() + " " + part_name(first.part));
    if (auto [it, added] = by_part.emplace(p.part.part, i); !added)
      throw UsageError(name + " and " + infos[it->second].path.string() + " are both " + part_name(p.part));
    const auto [begin, end] = part_groups(cl::groups_for(p.header.format, p.header.steps), p.part);
    if (p.first_group != begin || p.group_count != end - begin)
      throw FileError(p.path, "holds groups " + std::to_string(p.first_group) + ".." +
                                  std::to_string(p.first_group + p.group_count) + ", but " + part_name(p.part) +
                                  " is groups " + std::to_string(begin) + ".." + std::to_string(end));
  }
  for (uint32_t k = 1; k <= first.part.parts; ++k)
    if (!by_part.count(k))
      throw UsageError(part_name({k, first.part.parts}) + " is missing (given: " + std::to_string(parts.size()) +
                       " of " + std::to_string(first.part.parts) + ")");
  ContainerWriter writer(out, first.header);
  const uint32_t groups = uint32_t(cl::groups_for(first.header.format, first.header.steps));
  std::vector<uint8_t> stored;
  uint32_t done = 0;
  for (const auto& [k, i] : by_part) {
    File f(std::fopen(infos[i].path.c_str(), "rb"));
    if (!f) throw FileError(infos[i].path, std::string("cannot open: ") + std::strerror(errno));
    for (size_t g = 0; g < entries[i].size(); ++g) {
      const Entry& e = entries[i][g];
      stored.resize(e.stored);
      seek(f.get(), infos[i].path, e.offset);
      read_exact(f.get(), infos[i].path, stored.data(), stored.size(), "groups");
      if (cl::checksum(stored) != e.checksum)
        throw FileError(infos[i].path, "group " + std::to_string(infos[i].first_group + g) +
                                           " is damaged: its checksum does not match its bytes");
      writer.add_stored(stored, e.decoded);
      report(progress, "merge", ++done, groups);
    }
  }
  writer.commit();
}

}  // namespace pvtc
