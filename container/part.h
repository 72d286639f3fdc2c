// Encoding across processes or machines (docs/container-format.md, "Part files"). Groups are independent,
// so part K of N of an encode holds a contiguous run of them, already through stage 1, beside the header the
// whole container will have; merge_parts() writes that container from the N parts, byte for byte the file
// one process would have written. Any scheduler can run the parts (examples/dask_encode.py, a Slurm array).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "container/container.h"
#include "util/progress.h"

namespace pvtc {

// Part `part` of `parts`, counted from 1.
struct PartSpec {
  uint32_t part = 1, parts = 1;
  friend bool operator==(const PartSpec&, const PartSpec&) = default;
};

// "K/N" with 1 <= K <= N; nullopt otherwise.
std::optional<PartSpec> parse_part(std::string_view text);

// The groups [first, end) of a part: the groups split as evenly as they go, in order; a part may be empty
// when there are more parts than groups.
std::pair<uint32_t, uint32_t> part_groups(uint64_t groups, PartSpec part);

// Writes a part file atomically: nothing under `path` until commit().
class PartWriter {
 public:
  PartWriter(const std::filesystem::path& path, const ContainerHeader& header, PartSpec part, uint32_t first_group,
             uint32_t group_count, const std::string& input_id);
  ~PartWriter();
  void add_stored(std::span<const uint8_t> stored, uint64_t decoded_size);
  void commit();  // throws unless exactly group_count groups were added

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What a part file says of itself (read and checked by merge_parts; `pvtc merge` names the parts by it).
struct PartInfo {
  std::filesystem::path path;
  ContainerHeader header;
  PartSpec part;
  uint32_t first_group = 0, group_count = 0;
  std::string input_id;
};
// FileError naming the file for anything but a whole, undamaged part file.
PartInfo read_part_info(const std::filesystem::path& path);

// Joins the parts (any order) into the container `out`, atomically. FileError naming the part for a
// damaged one; UsageError naming it for a missing, duplicate or mismatched part (another input, format,
// option or part count). Progress "merge" per group.
void merge_parts(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out,
                 const Progress& progress = {});

}  // namespace pvtc
