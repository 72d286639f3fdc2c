#include "codec/astc_group_decode.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace pvtc::astc {

void decode_group_into(Format f, Extent3 extent, std::span<const uint8_t> payload, Model model,
                       std::span<const std::span<uint8_t>> out) {
  const FormatInfo& info = format_info(f);
  const Footprint fp = info.block;
  const uint32_t bx = blocks_x(f, extent), by = blocks_y(f, extent), n = info.steps_per_group;
  const uint64_t rows = uint64_t(by) * blocks_z(f, extent);
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows), [&](const tbb::blocked_range<uint64_t>& r) {
    uint8_t rgba[4 * 6 * 6 * 6];  // the largest footprint's texels (12x12 = 144 and 6x6x6 = 216)
    for (uint64_t row = r.begin(); row != r.end(); ++row) {
      const uint32_t j = uint32_t(row % by), k = uint32_t(row / by);
      for (uint32_t i = 0; i < bx; ++i) {
        const uint8_t* block = payload.data() + ((row * bx) + i) * info.block_bytes;
        decode_block(std::span<const uint8_t, 16>(block, 16), fp, model, rgba);
        // texels x fastest, then y, then z, as ASTC orders them; those beyond the extent are padding
        for (uint32_t dz = 0; dz < fp.z; ++dz) {
          const uint32_t z = k * fp.z + dz;
          if (z >= extent.z) break;
          for (uint32_t dy = 0; dy < fp.y; ++dy) {
            const uint32_t y = j * fp.y + dy;
            if (y >= extent.y) break;
            const uint32_t x0 = i * fp.x, w = std::min(fp.x, extent.x - x0);
            const uint8_t* t = rgba + 4 * ((dz * fp.y + dy) * fp.x);
            const uint64_t v = extent.index(x0, y, z);
            for (uint32_t dx = 0; dx < w; ++dx)
              for (uint32_t c = 0; c < n; ++c) out[c][v + dx] = t[4 * dx + c];
          }
        }
      }
    }
  });
}

void decode_group_channel(Format f, Extent3 extent, std::span<const uint8_t> payload, Model model, uint32_t channel,
                          std::span<uint8_t> out) {
  const FormatInfo& info = format_info(f);
  const Footprint fp = info.block;
  const Extent3 pe = padded_extent(f, extent);
  const uint32_t bx = blocks_x(f, extent), by = blocks_y(f, extent);
  const uint64_t rows = uint64_t(by) * blocks_z(f, extent);
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows), [&](const tbb::blocked_range<uint64_t>& r) {
    uint8_t rgba[4 * 6 * 6 * 6];  // the largest footprint's texels
    for (uint64_t row = r.begin(); row != r.end(); ++row) {
      const uint32_t j = uint32_t(row % by), k = uint32_t(row / by);
      for (uint32_t i = 0; i < bx; ++i) {
        decode_block(std::span<const uint8_t, 16>(payload.data() + (row * bx + i) * info.block_bytes, 16), fp, model,
                     rgba);
        const uint8_t* t = rgba + channel;
        for (uint32_t dz = 0; dz < fp.z; ++dz)
          for (uint32_t dy = 0; dy < fp.y; ++dy) {
            uint8_t* o = out.data() + pe.index(i * fp.x, j * fp.y + dy, k * fp.z + dz);
            for (uint32_t dx = 0; dx < fp.x; ++dx, t += 4) o[dx] = *t;
          }
      }
    }
  });
}

}  // namespace pvtc::astc
