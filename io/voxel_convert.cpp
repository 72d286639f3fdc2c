#include "io/voxel_convert.h"

#include <bit>
#include <cstring>

namespace pvtc::io {

namespace {

template <size_t N>
uint64_t assemble(const uint8_t* p, bool big_endian) {
  uint64_t v = 0;
  for (size_t i = 0; i < N; ++i) v |= uint64_t(p[big_endian ? N - 1 - i : i]) << (8 * i);
  return v;
}

}  // namespace

bool host_is_little_endian() { return std::endian::native == std::endian::little; }

void convert_to_float(const uint8_t* bytes, VoxelType type, bool big_endian, size_t count, float* out) {
  switch (type) {
    case VoxelType::U8:
      for (size_t i = 0; i < count; ++i) out[i] = float(bytes[i]);
      return;
    case VoxelType::I16:
      for (size_t i = 0; i < count; ++i) out[i] = float(int16_t(uint16_t(assemble<2>(bytes + 2 * i, big_endian))));
      return;
    case VoxelType::U16:
      for (size_t i = 0; i < count; ++i) out[i] = float(uint16_t(assemble<2>(bytes + 2 * i, big_endian)));
      return;
    case VoxelType::F32:
      for (size_t i = 0; i < count; ++i) {
        uint32_t u = uint32_t(assemble<4>(bytes + 4 * i, big_endian));
        std::memcpy(&out[i], &u, 4);
      }
      return;
    case VoxelType::F64:
      for (size_t i = 0; i < count; ++i) {
        uint64_t u = assemble<8>(bytes + 8 * i, big_endian);
        double d;
        std::memcpy(&d, &u, 8);
        out[i] = float(d);
      }
      return;
  }
}

}  // namespace pvtc::io
