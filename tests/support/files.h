// Small file helpers for tests: whole-file reads and writes, byte flips.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace pvtc::test {

std::vector<uint8_t> read_bytes(const std::filesystem::path& p);
void write_bytes(const std::filesystem::path& p, const std::vector<uint8_t>& bytes);

}  // namespace pvtc::test
