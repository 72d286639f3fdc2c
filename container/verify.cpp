#include "container/verify.h"

#include <algorithm>
#include <fstream>

#include "container/layout.h"
#include "util/endian.h"
#include "util/error.h"

namespace pvtc {

namespace {

// FileError messages start with the file's name; the report names the file once.
std::string problem_of(const FileError& e) {
  std::string msg = e.what(), prefix = e.file().string() + ": ";
  return msg.rfind(prefix, 0) == 0 ? msg.substr(prefix.size()) : msg;
}

// Whether the file starts like a container this build reads; otherwise the reason it does not.
std::optional<std::string> not_a_container(const std::filesystem::path& path) {
  namespace cl = container_layout;
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  uint8_t head[6] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (in.gcount() < 4 || !std::equal(head, head + 4, cl::kMagic)) return "not a PVTC container (no \"PVTC\" magic)";
  uint16_t version = load_le16(head + cl::kVersionAt);
  if (in.gcount() == 6 && (version < cl::kMinVersion || version > cl::kMaxVersion))
    return "unsupported container format version " + std::to_string(version) + " (this build reads versions " +
           std::to_string(cl::kMinVersion) + " to " + std::to_string(cl::kMaxVersion) + ")";
  return std::nullopt;
}

}  // namespace

VerifyReport verify_container(const std::filesystem::path& path, const Progress& progress) {
  VerifyReport r;
  if (auto why = not_a_container(path)) {
    r.status = VerifyReport::Status::NotContainer;
    r.problems.push_back({std::nullopt, *why});
    return r;
  }
  std::optional<ContainerReader> reader;
  try {
    reader.emplace(ContainerReader::open(path));
  } catch (const FileError& e) {
    r.status = VerifyReport::Status::Damaged;
    r.problems.push_back({std::nullopt, problem_of(e)});
    return r;
  }
  r.header = reader->header();
  r.groups = reader->group_count();
  r.file_size = reader->file_size();
  for (uint32_t g = 0; g < r.groups; ++g) {
    try {
      reader->read_group(g);
      ++r.groups_good;
    } catch (const FileError& e) {
      r.problems.push_back({g, problem_of(e)});
    }
    pvtc::report(progress, "verify", g + 1, r.groups);
  }
  if (!r.problems.empty()) r.status = VerifyReport::Status::Damaged;
  return r;
}

}  // namespace pvtc
