// Whole-file verification (pvtc verify): the header, the index and every group's checksum and stage-1
// stream, reporting every problem found instead of stopping at the first damaged group.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "container/container.h"
#include "util/progress.h"

namespace pvtc {

struct VerifyProblem {
  std::optional<uint32_t> group;  // none for header and index problems
  std::string problem;            // "group 3 (steps 9-11): checksum mismatch ..."
};

struct VerifyReport {
  enum class Status {
    Ok,            // every checksum and stream is good
    Damaged,       // a PVTC container of this version, with the problems listed
    NotContainer,  // unreadable, no PVTC magic, or another format version
  };
  Status status = Status::Ok;
  std::optional<ContainerHeader> header;  // when the header and index were good
  uint32_t groups = 0;
  uint32_t groups_good = 0;
  uint64_t file_size = 0;
  std::vector<VerifyProblem> problems;
};

VerifyReport verify_container(const std::filesystem::path& path, const Progress& progress = {});

}  // namespace pvtc
