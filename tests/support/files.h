// Small file helpers for tests and seed writers: whole-file reads and writes, gzip streams.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace pvtc::test {

std::vector<uint8_t> read_bytes(const std::filesystem::path& p);
void write_bytes(const std::filesystem::path& p, const std::vector<uint8_t>& bytes);
// `bytes` as one gzip stream (zlib, windowBits 15 + 16), as teem and libnifti read .gz data.
std::vector<uint8_t> gzip_bytes(const std::vector<uint8_t>& bytes, int level = 9);

}  // namespace pvtc::test
