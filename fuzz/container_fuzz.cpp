// The container reader (container/container.h) on arbitrary bytes: header, index, every group's stored
// bytes, LZO stage 1, then the decode of every step (container/decode.h), as `pvtc decode` does.
//
// Every part of a container is checksummed, so a mutated file almost always stops at the first checksum.
// Each input is therefore read twice: as given (the checksum checks themselves are under test), and
// "resealed" — file length and every checksum recomputed over the mutated bytes — so that the fields
// behind the checksums are reached too.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "container/container.h"
#include "container/decode.h"
#include "container/layout.h"
#include "fuzz/fuzz_support.h"
#include "util/endian.h"

namespace {

namespace cl = pvtc::container_layout;

// Recomputes what a writer would have written around the mutated fields; leaves ranges that do not fit
// the bytes alone (the reader must reject those by itself).
std::vector<uint8_t> reseal(const uint8_t* data, size_t size) {
  std::vector<uint8_t> b(data, data + size);
  if (b.size() < cl::kHeaderBytes) return b;
  pvtc::store_le64(b.data() + cl::kFileBytesAt, b.size());
  pvtc::store_le64(b.data() + cl::kHeaderChecksumAt, cl::checksum({b.data(), cl::kHeaderChecksumAt}));
  uint64_t groups = pvtc::load_le32(b.data() + cl::kGroupCountAt);
  uint64_t index_end = cl::kHeaderBytes + groups * cl::kEntryBytes;  // groups < 2^32: no overflow
  if (index_end + cl::kIndexChecksumBytes > b.size()) return b;
  for (uint64_t g = 0; g < groups; ++g) {
    uint8_t* e = b.data() + cl::kHeaderBytes + g * cl::kEntryBytes;
    uint64_t offset = pvtc::load_le64(e + cl::kEntryOffsetAt), stored = pvtc::load_le64(e + cl::kEntryStoredAt);
    if (offset <= b.size() && stored <= b.size() - offset)
      pvtc::store_le64(e + cl::kEntryChecksumAt, cl::checksum({b.data() + offset, stored}));
  }
  pvtc::store_le64(b.data() + index_end, cl::checksum({b.data() + cl::kHeaderBytes, index_end - cl::kHeaderBytes}));
  return b;
}

void read_everything(const std::vector<uint8_t>& bytes) {
  auto path = pvtc::fuzz::write_scratch("input.pvtc", bytes.data(), bytes.size());
  pvtc::fuzz::expect_clean([&] {
    pvtc::ContainerReader r = pvtc::ContainerReader::open(path);
    for (uint32_t g = 0; g < r.group_count(); ++g) r.read_group(g);
    pvtc::decode_container(r, pvtc::decode_options_for(r.header(), "auto", false));
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> given(data, data + size);
  read_everything(given);
  std::vector<uint8_t> sealed = reseal(data, size);
  if (sealed != given) read_everything(sealed);
  return 0;
}
