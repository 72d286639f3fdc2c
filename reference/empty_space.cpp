#include "reference/empty_space.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "codec/block_range.h"
#include "reference/transfer_table.h"

namespace pvtc::reference {
namespace {

// Per brick bx of one texel row (C channels a texel, the first one used): min and max over texels
// bx·B .. bx·B + B (the brick and the next texel), clamped to the row.
template <uint32_t C>
void row_ranges(const uint8_t* row, uint32_t width, uint32_t B, uint32_t nx, uint8_t* mn, uint8_t* mx) {
  uint32_t bx = 0;
#if defined(__SSE2__)
  // One channel, bricks of 4 (the finest level), four bricks at a time while they need no clamping: with
  // p[x] = min(row[x], row[x + 1]), a brick's range is min(p[4b .. 4b + 3]), the 32-bit lane of p that holds
  // them folded twice. The scalar loop below does the rest and is the model (empty_space_test.cpp).
  if (C == 1 && B == 4)
    for (; bx + 4 <= nx && size_t(bx) * 4 + 17 <= width; bx += 4) {
      const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + size_t(bx) * 4));
      const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + size_t(bx) * 4 + 1));
      __m128i lo = _mm_min_epu8(a, b), hi = _mm_max_epu8(a, b);
      lo = _mm_min_epu8(lo, _mm_srli_epi32(lo, 8));
      hi = _mm_max_epu8(hi, _mm_srli_epi32(hi, 8));
      lo = _mm_min_epu8(lo, _mm_srli_epi32(lo, 16));
      hi = _mm_max_epu8(hi, _mm_srli_epi32(hi, 16));
      const __m128i byte0 = _mm_set1_epi32(0xff);
      lo = _mm_and_si128(lo, byte0), hi = _mm_and_si128(hi, byte0);
      lo = _mm_packus_epi16(_mm_packs_epi32(lo, lo), lo);
      hi = _mm_packus_epi16(_mm_packs_epi32(hi, hi), hi);
      const uint32_t l4 = uint32_t(_mm_cvtsi128_si32(lo)), h4 = uint32_t(_mm_cvtsi128_si32(hi));
      std::memcpy(mn + bx, &l4, 4);
      std::memcpy(mx + bx, &h4, 4);
    }
#endif
  for (; bx < nx; ++bx) {
    const uint32_t end = std::min(bx * B + B, width - 1);
    uint8_t lo = 255, hi = 0;
    for (uint32_t x = bx * B; x <= end; ++x) {
      lo = std::min(lo, row[x * C]);
      hi = std::max(hi, row[x * C]);
    }
    mn[bx] = lo;
    mx[bx] = hi;
  }
}

void merge_ranges(const uint8_t* mn, const uint8_t* mx, size_t n, uint8_t* out_mn, uint8_t* out_mx) {
  size_t i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= n; i += 16) {
    const auto at = [i](const uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)); };
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out_mn + i), _mm_min_epu8(at(out_mn), at(mn)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out_mx + i), _mm_max_epu8(at(out_mx), at(mx)));
  }
#endif
  for (; i < n; ++i) {
    out_mn[i] = std::min(out_mn[i], mn[i]);
    out_mx[i] = std::max(out_mx[i], mx[i]);
  }
}

}  // namespace

template <typename Planes>
void EmptySpace::build(const Scene& scene, Format format, Extent3 t, const Planes& planes) {
  texture_ = t;
  for (uint32_t l = 0; l < kEmptyLevels; ++l) {
    Level& L = levels_[l];
    L.shift = kBrickShift[l];
    const uint32_t b = 1u << L.shift;
    L.nx = (t.x + b - 1) / b;
    L.ny = (t.y + b - 1) / b;
    L.nz = (t.z + b - 1) / b;
    L.empty.assign(size_t(L.nx) * L.ny * L.nz, 0);
  }
  // nonzero[i]: entries 0..i−1 that are not (0, 0, 0, 0).
  std::array<int, kTransferTableSize + 1> nonzero{};
  for (uint32_t i = 0; i < kTransferTableSize; ++i) {
    const Texel& e = scene.transfer[i];
    nonzero[i + 1] = nonzero[i] + (e[0] | e[1] | e[2] | e[3] ? 1 : 0);
  }
  // The CCC offset in 8-bit units: k·15/255·255 − 7 ∈ [−7, 8] (exact), k/16·255 − 7 ≤ 8.94 (thesis).
  const bool epvtc = format == Format::EPVTC;
  const double max_offset = !epvtc ? 0 : scene.ccc == CccFormula::Exact ? 8.0 : 255.0 / 16 - 7;
  const double min_offset = !epvtc ? 0 : -7.0;

  // The finest level: per brick the min/max of the channel over the brick and the next texel along each
  // axis, separably (per plane along x and y, then along z).
  Level& f = levels_[0];
  const uint32_t B = 1u << f.shift;
  const size_t plane = size_t(f.nx) * f.ny;
  std::vector<uint8_t> pmn(plane * t.z), pmx(plane * t.z);  // per texel plane z and brick (bx, by)
  tbb::parallel_for(uint32_t(0), t.z, [&](uint32_t z) { planes(z, &pmn[plane * z], &pmx[plane * z]); });
  tbb::parallel_for(uint32_t(0), f.nz, [&](uint32_t bz) {
    std::vector<uint8_t> mn(plane, 255), mx(plane, 0);
    for (uint32_t z = bz * B; z <= std::min(bz * B + B, t.z - 1); ++z)
      merge_ranges(&pmn[plane * z], &pmx[plane * z], plane, mn.data(), mx.data());
    for (size_t b = 0; b < plane; ++b) {
      // Filtering stays within the taps' range; the correction adds [min_offset, max_offset]; the lookup
      // reads the entries around value·256/255 − 0.5. Two entries of margin cover every rounding.
      const int lo = std::max(0, int(std::floor(mn[b] + min_offset)) - 2);
      const int hi = std::min(int(kTransferTableSize) - 1, int(std::ceil(mx[b] + max_offset)) + 2);
      f.empty[plane * bz + b] = lo > hi || nonzero[hi + 1] - nonzero[lo] == 0;
    }
  });

  // Coarser levels: empty when every finer brick inside is.
  for (uint32_t l = 1; l < kEmptyLevels; ++l) {
    const Level& fine = levels_[l - 1];
    Level& c = levels_[l];
    const uint32_t r = 1u << (c.shift - fine.shift);
    tbb::parallel_for(uint32_t(0), c.nz, [&](uint32_t bz) {
      for (uint32_t by = 0; by < c.ny; ++by)
        for (uint32_t bx = 0; bx < c.nx; ++bx) {
          bool empty = true;
          for (uint32_t z = bz * r; empty && z < std::min(bz * r + r, fine.nz); ++z)
            for (uint32_t y = by * r; empty && y < std::min(by * r + r, fine.ny); ++y)
              for (uint32_t x = bx * r; empty && x < std::min(bx * r + r, fine.nx); ++x)
                empty = fine.empty[(size_t(z) * fine.ny + y) * fine.nx + x] != 0;
          c.empty[(size_t(bz) * c.ny + by) * c.nx + bx] = empty;
        }
    });
  }
  any_ = empty_bricks(0) > 0;
  for (uint32_t l = 0; l < kMaxReach.size(); ++l) build_reach(l);
}

namespace {

// out[i] = min(a[i], b[i], c[i]) over n bytes.
void min3(const uint8_t* a, const uint8_t* b, const uint8_t* c, uint8_t* out, size_t n) {
  size_t i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= n; i += 16) {
    const auto load = [i](const uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)); };
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_min_epu8(_mm_min_epu8(load(a), load(b)), load(c)));
  }
#endif
  for (; i < n; ++i) out[i] = std::min({a[i], b[i], c[i]});
}

// One erosion step of an nx × ny × nz grid of 0/1 bytes by the 3×3×3 cube, separably (x, y, then z into
// `out`, `tmp` between); a neighbour past an edge is taken as the brick itself (past the edges is empty).
void erode(const std::vector<uint8_t>& in, std::vector<uint8_t>& tmp, std::vector<uint8_t>& out, size_t nx, size_t ny,
           size_t nz) {
  const size_t plane = nx * ny;
  for (size_t r = 0; r < ny * nz; ++r) {
    const uint8_t* a = &in[r * nx];
    uint8_t* t = &tmp[r * nx];
    if (nx == 1) {
      t[0] = a[0];
      continue;
    }
    t[0] = std::min(a[0], a[1]);
    min3(a, a + 1, a + 2, t + 1, nx - 2);
    t[nx - 1] = std::min(a[nx - 2], a[nx - 1]);
  }
  for (size_t z = 0; z < nz; ++z)
    for (size_t y = 0; y < ny; ++y) {
      const uint8_t* mid = &tmp[z * plane + y * nx];
      min3(y > 0 ? mid - nx : mid, mid, y + 1 < ny ? mid + nx : mid, &out[z * plane + y * nx], nx);
    }
  std::swap(out, tmp);
  for (size_t z = 0; z < nz; ++z) {
    const uint8_t* mid = &tmp[z * plane];
    min3(z > 0 ? mid - plane : mid, mid, z + 1 < nz ? mid + plane : mid, &out[z * plane], plane);
  }
}

}  // namespace

// A brick's distance is r when the cube of radius r − 1 around it holds only empty bricks and that of radius r
// does not: one plus the number of erosions of the set of empty bricks by the 3×3×3 cube that the brick
// survives. Each level stops at its cap.
void EmptySpace::build_reach(uint32_t level) {
  const Level& c = levels_[level];
  std::vector<uint8_t> cur(c.empty), tmp(cur.size()), next(cur.size());
  std::vector<uint8_t>& reach = reach_[level];
  reach = cur;
  for (uint32_t r = 1; r < kMaxReach[level]; ++r) {
    erode(cur, tmp, next, c.nx, c.ny, c.nz);
    std::swap(cur, next);
    bool any = false;
    for (size_t b = 0; b < cur.size(); ++b) {
      reach[b] = uint8_t(reach[b] + cur[b]);
      any = any || cur[b];
    }
    if (!any) break;
  }
}

EmptySpace::EmptySpace(const Scene& scene, const FrameTexels& vol) {
  const Extent3 t = vol.texture;
  const uint32_t ch = vol.channels;
  const uint32_t B = 1u << kBrickShift[0];
  const uint32_t nx = (t.x + B - 1) / B, ny = (t.y + B - 1) / B;
  build(scene, vol.format, t, [&](uint32_t z, uint8_t* mn, uint8_t* mx) {
    std::vector<uint8_t> rmn(size_t(t.y) * nx), rmx(size_t(t.y) * nx);  // per row y and brick bx
    for (uint32_t y = 0; y < t.y; ++y) {
      const uint8_t* row = vol.data + (size_t(z) * t.y + y) * t.x * ch;
      if (ch == 1)
        row_ranges<1>(row, t.x, B, nx, &rmn[size_t(y) * nx], &rmx[size_t(y) * nx]);
      else
        row_ranges<2>(row, t.x, B, nx, &rmn[size_t(y) * nx], &rmx[size_t(y) * nx]);
    }
    for (uint32_t by = 0; by < ny; ++by) {
      std::fill_n(mn + size_t(by) * nx, nx, uint8_t(255));
      std::fill_n(mx + size_t(by) * nx, nx, uint8_t(0));
      for (uint32_t y = by * B; y <= std::min(by * B + B, t.y - 1); ++y)
        merge_ranges(&rmn[size_t(y) * nx], &rmx[size_t(y) * nx], nx, mn + size_t(by) * nx, mx + size_t(by) * nx);
    }
  });
}

EmptySpace::EmptySpace(const Scene& scene, const FrameGroup& group, DecodeProfile profile) {
  const auto bytes = group_bytes(group.format, group.extent);
  if (!bytes || group.payload.size() != *bytes || group.channel >= format_info(group.format).steps_per_group)
    throw std::invalid_argument("EmptySpace: a " + std::string(to_string(group.format)) + " group of extent " +
                                group.extent.to_string() + ", channel " + std::to_string(group.channel) + ", with " +
                                std::to_string(group.payload.size()) + " payload bytes");
  if (group.format == Format::Raw) {
    *this = EmptySpace(scene, FrameTexels{Format::Raw, group.extent, group.extent, 1, group.payload.data()});
    return;
  }
  static_assert(kBrickShift[0] == 2, "the finest bricks are one block wide and high");
  const Format fmt = group.format;
  const Extent3 t = padded_extent(fmt, group.extent);
  const uint32_t bx = blocks_x(fmt, group.extent), by = blocks_y(fmt, group.extent);
  const uint32_t bb = format_info(fmt).block_bytes;
  const PackedPalettes& pal = packed_palettes(profile);
  const uint8_t* payload = group.payload.data();
  // Brick (i, j) of plane z covers block (i, j), column 0 of block (i + 1, j), row 0 of block (i, j + 1) and
  // texel 0 of block (i + 1, j + 1) — those past the texture's edge left out, as the texel rows clamp.
  build(scene, fmt, t, [&](uint32_t z, uint8_t* mn, uint8_t* mx) {
    // Per block of the layer: the range over all texels, column 0, row 0 and texel 0.
    thread_local std::vector<std::array<ChannelRange, 4>> ranges;
    ranges.resize(size_t(bx) * by);
    const uint8_t* block = payload + uint64_t(z) * by * bx * bb;
    for (size_t b = 0; b < ranges.size(); ++b, block += bb) {
      const BlockChannel c = BlockChannel::of(pal, fmt, block, group.channel);
      ranges[b] = c.ranges4();
    }
    for (uint32_t j = 0; j < by; ++j)
      for (uint32_t i = 0; i < bx; ++i) {
        const size_t b = size_t(j) * bx + i;
        ChannelRange r = ranges[b][0];
        const auto add = [&r](ChannelRange q) {
          r.lo = std::min(r.lo, q.lo);
          r.hi = std::max(r.hi, q.hi);
        };
        if (i + 1 < bx) add(ranges[b + 1][1]);
        if (j + 1 < by) add(ranges[b + bx][2]);
        if (i + 1 < bx && j + 1 < by) add(ranges[b + bx + 1][3]);
        mn[b] = r.lo;
        mx[b] = r.hi;
      }
  });
}

std::vector<uint8_t> EmptySpace::blocks_read() const {
  static_assert(kBrickShift[0] == 2, "the finest bricks are one block wide and high");
  const Level& f = levels_[0];
  const uint32_t bx = f.nx, by = f.ny, tz = texture_.z;
  std::vector<uint8_t> read(size_t(bx) * by * tz, 0);
  // Layer z holds texels of bricks z / 4 and, for z a multiple of 4 past 0, the next texel of brick z / 4 − 1.
  tbb::parallel_for(uint32_t(0), tz, [&](uint32_t z) {
    uint8_t* out = &read[size_t(z) * by * bx];
    for (uint32_t bz = (z % 4 == 0 && z > 0 ? z / 4 - 1 : z / 4); bz <= z / 4; ++bz)
      for (uint32_t j = 0; j < by; ++j)
        for (uint32_t i = 0; i < bx; ++i)
          if (!f.empty[(size_t(bz) * by + j) * bx + i]) {
            const uint32_t i1 = std::min(i + 1, bx - 1), j1 = std::min(j + 1, by - 1);
            out[size_t(j) * bx + i] = out[size_t(j) * bx + i1] = 1;
            out[size_t(j1) * bx + i] = out[size_t(j1) * bx + i1] = 1;
          }
  });
  return read;
}

size_t EmptySpace::empty_bricks(uint32_t level) const {
  const std::vector<uint8_t>& e = levels_.at(level).empty;
  return size_t(std::count(e.begin(), e.end(), uint8_t(1)));
}

OccupiedSlices::OccupiedSlices(const EmptySpace& empty, const SliceGeometry& g, const BrickRay::Frame& map,
                               uint32_t width, uint32_t height)
    : tiles_x_((width + kTile - 1) / kTile) {
  const uint32_t n = uint32_t(g.slices.size());
  const size_t tiles = size_t(tiles_x_) * ((height + kTile - 1) / kTile);
  // t = T0 + M · (fx, fy, k), in texels: the columns of M are du, dv and the slice step, scaled per axis.
  std::array<double, 3> t0{}, margin{};
  std::array<std::array<double, 3>, 3> m{};
  for (size_t a = 0; a < 3; ++a) {
    t0[a] = map.base[a] * map.scale[a];
    m[a][0] = map.du[a] * map.scale[a];
    m[a][1] = map.dv[a] * map.scale[a];
    m[a][2] = map.dt[a];
    margin[a] = 1.5 + 2 * g.coord_error[a] * map.scale[a] + 1e-3;
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (n < 2 || !(std::abs(det) > 1e-12)) {  // no map to invert: every slice, as without this
    tiles_.assign(tiles, SliceRange{0, n});
    return;
  }
  std::array<std::array<double, 3>, 3> inv{};  // M⁻¹ by cofactors
  for (size_t r = 0; r < 3; ++r)
    for (size_t c = 0; c < 3; ++c) {
      const size_t r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      inv[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  // From the finest bricks (4³: a tighter range than whole 16³ bricks give, for a few microseconds per slab).
  constexpr uint32_t kLevel = 0;
  const Extent3 grid = empty.bricks(kLevel);
  const double edge = double(1u << kBrickShift[kLevel]);
  const std::vector<uint8_t>& table = empty.empty_table(kLevel);
  const uint32_t tiles_y = uint32_t(tiles / tiles_x_);
  // The box's preimage is the parallelepiped around the preimage of its centre with half-extents
  // Σ_a |M⁻¹[r][a]|·half_a: its bounding box, the same for every brick but for the centre.
  std::array<double, 3> half{};
  for (size_t r = 0; r < 3; ++r)
    for (size_t a = 0; a < 3; ++a) half[r] += std::abs(inv[r][a]) * (edge / 2 + margin[a]);
  tbb::enumerable_thread_specific<std::vector<SliceRange>> partial([&] {
    return std::vector<SliceRange>(tiles, SliceRange{n, 0});
  });
  tbb::parallel_for(uint32_t(0), grid.z, [&](uint32_t bz) {
    std::vector<SliceRange>& out = partial.local();
    for (uint32_t by = 0; by < grid.y; ++by)
      for (uint32_t bx = 0; bx < grid.x; ++bx) {
        if (table[(size_t(bz) * grid.y + by) * grid.x + bx]) continue;
        const double d[3] = {(bx + 0.5) * edge - t0[0], (by + 0.5) * edge - t0[1], (bz + 0.5) * edge - t0[2]};
        std::array<double, 3> lo{}, hi{};  // over fx, fy, k
        for (size_t r = 0; r < 3; ++r) {
          const double c = inv[r][0] * d[0] + inv[r][1] * d[1] + inv[r][2] * d[2];
          lo[r] = c - half[r];
          hi[r] = c + half[r];
        }
        // Pixels px with px + 0.5 in [lo, hi] (a pixel to spare either way), slices likewise.
        const double px0 = std::max(0.0, std::floor(lo[0] - 0.5) - 1),
                     px1 = std::min(width - 1.0, std::ceil(hi[0]) + 1);
        const double py0 = std::max(0.0, std::floor(lo[1] - 0.5) - 1),
                     py1 = std::min(height - 1.0, std::ceil(hi[1]) + 1);
        const double k0 = std::max(0.0, std::floor(lo[2]) - 2), k1 = std::min(double(n), std::ceil(hi[2]) + 3);
        if (px0 > px1 || py0 > py1 || k0 >= k1) continue;
        for (uint32_t ty = uint32_t(py0) / kTile; ty <= std::min(tiles_y - 1, uint32_t(py1) / kTile); ++ty)
          for (uint32_t tx = uint32_t(px0) / kTile; tx <= std::min(tiles_x_ - 1, uint32_t(px1) / kTile); ++tx) {
            SliceRange& r = out[size_t(ty) * tiles_x_ + tx];
            r.first = std::min(r.first, uint32_t(k0));
            r.last = std::max(r.last, uint32_t(k1));
          }
      }
  });
  tiles_.assign(tiles, SliceRange{n, 0});
  for (const std::vector<SliceRange>& p : partial)
    for (size_t t = 0; t < tiles; ++t) {
      tiles_[t].first = std::min(tiles_[t].first, p[t].first);
      tiles_[t].last = std::max(tiles_[t].last, p[t].last);
    }
}

BrickRay::Frame::Frame(const SliceGeometry& g, const std::array<double, 3>& texel_scale) : n(double(g.slices.size())) {
  const std::array<double, 3> dk = slice_step(g);
  for (size_t a = 0; a < 3; ++a) {
    base[a] = g.slices.front().base[a];
    du[a] = g.du[a];
    dv[a] = g.dv[a];
    scale[a] = texel_scale[a];
    dt[a] = dk[a] * texel_scale[a];
    moves[a] = std::abs(dt[a]) * n > 1e-4;
    inv[a] = moves[a] ? 1.0 / dt[a] : 0.0;
    eps_fixed[a] = 0.01 + 2 * (g.coord_error[a] * texel_scale[a] + (std::abs(dt[a]) * n + 1) * 0x1p-22);
    // Each end is a sum of terms below (texture size + largest brick + |t0| + 1)·|inv| and n (texture size ≤
    // 2·texel_scale: the padding adds at most 3 texels), a few roundings of 2^−53 each: 2^−48 is plenty.
    big_fixed[a] = 2 * texel_scale[a] + double(1u << kBrickShift.back()) + 1;
  }
}

BrickRay::BrickRay(const Frame& f, float fx, float fy) : slices_(uint32_t(f.n)) {
  double err = 0;  // the double rounding of the interval ends, in slices
  for (size_t a = 0; a < 3; ++a) {
    const double c = f.base[a] + double(fx) * f.du[a] + double(fy) * f.dv[a];
    const double t0 = c * f.scale[a];
    t0_[a] = t0;
    eps_[a] = f.eps_fixed[a] + 2 * std::abs(t0) * 0x1p-22;
    moves_[a] = f.moves[a];
    if (!moves_[a]) continue;
    const double inv = f.inv[a];
    inv_[a] = inv;
    // Slices with t in [L + 0.5 + ε, L + B + 0.5 − ε]: k between (L + 0.5 + ε − t0)·inv and (L + B + 0.5 − ε − t0)·inv.
    const double c_first = (0.5 + eps_[a] - t0) * inv, c_last = (0.5 - eps_[a] - t0) * inv;
    const bool up = f.dt[a] > 0;
    lo_edge_[a] = up ? 0 : 1;
    lo_c_[a] = up ? c_first : c_last;
    hi_edge_[a] = up ? 1 : 0;
    hi_c_[a] = up ? c_last : c_first;
    err = std::max(err, ((f.big_fixed[a] + std::abs(t0)) * std::abs(inv) + f.n) * 0x1p-48);
  }
  delta_ = 1e-3 + err;
}

}  // namespace pvtc::reference
