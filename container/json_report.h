// The JSON reports of a container (`pvtc info --json`, `pvtc verify --json`), one definition for the CLI
// and the Python module (python/). Text, as printed: nlohmann-json, two-space indent, keys sorted.
#pragma once

#include <string>

#include "container/container.h"
#include "container/verify.h"

namespace pvtc {

// The header, every group's offset, sizes, ratio and checksum, and the totals; `file` is how the report
// names the container.
std::string info_json(const ContainerReader& reader, const std::string& file);

// "OK", "DAMAGED" or "NOT A CONTAINER".
std::string_view verify_verdict(const VerifyReport& report);
// The verdict, the group counts and every problem found.
std::string verify_json(const VerifyReport& report, const std::string& file);

}  // namespace pvtc
