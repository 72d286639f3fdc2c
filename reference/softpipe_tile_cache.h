// The arithmetic of defect softpipe-3d-stale-tile (driver_defect.h): which texel each tap of a 3D linear
// fetch really reads on softpipe. Read from Mesa 22.3's sources and held to the driver by the trilinear
// probe (docs/driver-models.md, "Defects"):
//  - the texture tile cache (sp_tex_tile_cache.[ch]) holds 32×32-texel tiles of one z slice in 16 entries,
//    direct-mapped: tile (tx, ty, z) of level 0 goes to entry (tx + 9·ty + z) mod 16 (tex_cache_pos);
//  - a fetch (get_texel_3d) loads its tile into that entry if the entry holds another, and returns a pointer
//    to the texel inside the entry;
//  - img_filter_3d_linear (sp_tex_sample.c) fetches all eight taps, (x0,y0,z0), (x1,y0,z0), (x0,y1,z0),
//    (x1,y1,z0), then the same four at z1, and only then interpolates through the eight pointers.
// So a tap whose entry a later fetch of the same sample refilled reads the later tile at its own in-tile
// offset. Under CLAMP_TO_EDGE that happens exactly where x0 = 32t + 31, x1 = x0 + 1 and z1 = z0 + 1: tile
// (t + 1, ty, z0) and tile (t, ty, z1) share an entry, and the taps (x1, y, z0) read (x1 − 32, y, z1).
// No state outlives a fetch (each fetch revalidates its entry), so a sample's value depends on its own taps
// alone, never on the fragments before it. 2D and 2D-array fetches read one slice: their four entries
// (t, t + 1, t + 9, t + 10) never collide.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace pvtc::reference {

struct TapCoord {
  int32_t x = 0, y = 0, z = 0;
  bool operator==(const TapCoord&) const = default;
};

inline constexpr int32_t kSoftpipeTileSize = 32;
inline constexpr uint32_t kSoftpipeTileEntries = 16;

// The cache entry of the tile holding texel (x, y, z) of level 0.
constexpr uint32_t softpipe_tile_entry(const TapCoord& t) {
  return (uint32_t(t.x / kSoftpipeTileSize) + 9 * uint32_t(t.y / kSoftpipeTileSize) + uint32_t(t.z)) %
         kSoftpipeTileEntries;
}

// The eight taps of a 3D linear fetch in softpipe's fetch order (texel coordinates, after wrapping).
constexpr std::array<TapCoord, 8> softpipe_3d_taps(int32_t x0, int32_t x1, int32_t y0, int32_t y1, int32_t z0,
                                                   int32_t z1) {
  return {
      {{x0, y0, z0}, {x1, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x0, y0, z1}, {x1, y0, z1}, {x0, y1, z1}, {x1, y1, z1}}};
}

// The texels those taps read: each reads, at its own offset inside a tile, the tile its entry holds once
// all eight fetches are done.
constexpr std::array<TapCoord, 8> softpipe_3d_reads(const std::array<TapCoord, 8>& taps) {
  std::array<int, kSoftpipeTileEntries> last{};
  for (auto& l : last) l = -1;
  for (int i = 0; i < 8; ++i) last[softpipe_tile_entry(taps[std::size_t(i)])] = i;
  std::array<TapCoord, 8> reads{};
  for (std::size_t i = 0; i < 8; ++i) {
    const TapCoord& held = taps[std::size_t(last[softpipe_tile_entry(taps[i])])];
    reads[i] = {held.x / kSoftpipeTileSize * kSoftpipeTileSize + taps[i].x % kSoftpipeTileSize,
                held.y / kSoftpipeTileSize * kSoftpipeTileSize + taps[i].y % kSoftpipeTileSize, held.z};
  }
  return reads;
}

}  // namespace pvtc::reference
