// Exact empty-space skipping for the reference renderer (docs/reference.md, "What is allowed for speed").
//
// A brick of texels is empty when every sample whose first taps (i0 along each axis) lie in it can only reach
// transfer-function entries that are all (0, 0, 0, 0): such a sample's source is zero, and blending a zero
// source leaves the RGBA8 destination unchanged, so skipping it changes no byte. The test covers the brick
// and the next texel along each axis (a sample's second taps), the CCC's offset range and two table entries
// of margin for the lookup's taps and roundings. Bricks come in levels of growing size (kBrickShift); a
// coarser brick is empty when all the finer ones it holds are. After an empty sample the renderer jumps over
// the following slices that provably sample the coarsest empty brick holding it (BrickRay) or, from an
// empty brick of level 1, the largest cube of empty level-1 bricks centred on it (EmptySpace::empty_cube:
// far from anything visible, one jump crosses many bricks).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

inline constexpr uint32_t kEmptyLevels = std::tuple_size_v<decltype(RenderStats::jumps)>;
// log2 of the brick edge per level, finest first: 4³, 16³ and 64³ texels. The finest decides which samples
// are skipped (small bricks reject less), the coarser ones how far a jump goes (a ray crosses a brick in
// about 2/3 of its edge on average, less the margins below).
inline constexpr std::array<uint32_t, kEmptyLevels> kBrickShift = {2, 4, 6};

// Texels [first[a], first[a] + edge[a]) along each axis a (a brick, or bricks around one; may reach past the
// texture's edges).
struct TexelBox {
  std::array<int32_t, 3> first{}, edge{};
};

class EmptySpace {
 public:
  // From decoded texels (the channel, the first of vol.channels bytes a texel), parallel over z.
  EmptySpace(const Scene& scene, const FrameTexels& vol);
  EmptySpace(const Scene& scene, const FrameVolume& vol) : EmptySpace(scene, vol.view()) {}
  // From a PVTC / E-PVTC group's blocks without decoding a texel (codec/block_range.h: the exact range of
  // each block's and each block column's and row's values), parallel over layers: the same tables as from
  // the decoded texels under `profile`. Raw groups: from the payload's voxels.
  EmptySpace(const Scene& scene, const FrameGroup& group, DecodeProfile profile);

  bool any() const { return any_; }
  // The coarsest level whose brick holding texel (i, j, k) is empty, or −1 when not even the finest is.
  int coarsest_empty(int32_t i, int32_t j, int32_t k) const {
    if (!levels_[0].at(i, j, k)) return -1;
    for (int l = int(kEmptyLevels) - 1; l > 0; --l)
      if (levels_[size_t(l)].at(i, j, k)) return l;
    return 0;
  }
  // For texel (i, j, k) in an empty brick of level `level` (0 or 1; coarsest_empty(i, j, k) >= level): the
  // cube of that level's bricks centred on that brick whose bricks are all empty, as large as the nearest
  // brick that is not allows (its chessboard distance in bricks, less one, either way; capped at
  // kMaxReach[level] − 1), kept within one brick of the texture's edges. Every texel of the cube inside the
  // texture is in an empty brick of the finest level.
  TexelBox empty_cube(uint32_t level, int32_t i, int32_t j, int32_t k) const {
    const Level& c = levels_[level];
    const uint32_t s = c.shift;
    const int32_t b = int32_t(1u << s);
    const int32_t r = reach_[level][c.index(i, j, k)] - 1;
    const int32_t idx[3] = {i, j, k}, size[3] = {int32_t(texture_.x), int32_t(texture_.y), int32_t(texture_.z)};
    TexelBox box;
    for (size_t a = 0; a < 3; ++a) {
      const int32_t lo = std::max(-b, ((idx[a] >> s) - r) * b), hi = std::min(size[a] + b, ((idx[a] >> s) + r + 1) * b);
      box.first[a] = lo;
      box.edge[a] = hi - lo;
    }
    return box;
  }
  // Per level with cubes: 1 + the largest chessboard radius empty_cube() uses.
  static constexpr std::array<uint8_t, 2> kMaxReach = {8, 16};
  // Empty bricks per level (for tests and the benchmark).
  size_t empty_bricks(uint32_t level) const;
  // The grid of level `level`'s bricks: its size in bricks and log2 of a brick's edge in texels.
  Extent3 bricks(uint32_t level) const {
    const Level& l = levels_.at(level);
    return {l.nx, l.ny, l.nz};
  }
  // Level `level`'s table, one byte per brick (1: empty), x fastest (for tests).
  const std::vector<uint8_t>& empty_table(uint32_t level) const { return levels_.at(level).empty; }
  // Per block of the texture (4×4 texels of one layer; index (z · blocks_y + j) · blocks_x + i): 1 where a
  // sample whose first taps are in a brick that is not empty at the finest level can read a texel — such a
  // brick and the next texel along each axis. The renderer decodes these blocks only; every other texel is
  // read by no sample that is not skipped. For a PVTC / E-PVTC texture (x and y multiples of 4).
  std::vector<uint8_t> blocks_read() const;

 private:
  struct Level {
    uint32_t shift = 0, nx = 0, ny = 0, nz = 0;
    std::vector<uint8_t> empty;
    // Of the brick holding texel (i, j, k), in the level's tables (empty, reach_).
    size_t index(int32_t i, int32_t j, int32_t k) const {
      return (size_t(uint32_t(k) >> shift) * ny + (uint32_t(j) >> shift)) * nx + (uint32_t(i) >> shift);
    }
    bool at(int32_t i, int32_t j, int32_t k) const { return empty[index(i, j, k)]; }
  };
  // Per texel plane z, the min and max of each finest brick's row of bricks (bx, by) over that plane (the
  // brick's texels and the next one along x and y): planes(z, mn, mx) fills levels_[0].nx · ny entries of
  // each. Defined and used in empty_space.cpp only.
  template <typename Planes>
  void build(const Scene& scene, Format format, Extent3 texture, const Planes& planes);

  // Per brick of levels 0 and 1: the chessboard distance, in bricks, to the nearest brick of the level that is
  // not empty (0 for such a brick; bricks past the texture's edge count as empty), at most kMaxReach.
  void build_reach(uint32_t level);

  std::array<Level, kEmptyLevels> levels_;
  std::array<std::vector<uint8_t>, kMaxReach.size()> reach_;
  Extent3 texture_;
  bool any_ = false;
};

// One pixel's ray through the slices' samples in texel units, t_a(k) = t0_a + k·dt_a (double, from the first
// and last slice's fp32 base), which is the taps' t·size of slice k up to ε_a: the fp32 error of v
// (SliceGeometry::coord_error) times the size plus the taps' two fp32 products, plus 0.01 texel to spare.
class BrickRay {
 public:
  // What every pixel's ray of a frame shares: per axis, the first slice's base and the steps per pixel and
  // slice in texels, 1/dt, and the error terms that do not depend on the pixel.
  struct Frame {
    Frame(const SliceGeometry& g, const std::array<double, 3>& texel_scale);
    std::array<double, 3> base{}, du{}, dv{}, scale{}, dt{}, inv{}, eps_fixed{}, big_fixed{};
    std::array<bool, 3> moves{};
    double n = 0;
  };

  BrickRay() = default;
  BrickRay(const Frame& f, float fx, float fy);
  BrickRay(const SliceGeometry& g, float fx, float fy, const std::array<double, 3>& texel_scale)
      : BrickRay(Frame(g, texel_scale), fx, fy) {}

  // The last slice k_last >= k such that every slice in (k, k_last] has its first taps in the brick of edge
  // 2^shift holding texel (i, j, l), or k when no slice after k provably does. Along each axis, t·size in
  // [L + 0.5 + ε, L + B + 0.5 − ε] (L the brick's first texel, B its edge) rounds to a first tap in
  // L..L + B − 1 (clamping to the texture keeps it in the last brick); the slices in all three such intervals,
  // each end shrunk by 10⁻³ slice plus a bound on the double rounding of the interval's ends.
  uint32_t last_slice_in_brick(uint32_t k, int32_t i, int32_t j, int32_t l, uint32_t shift) const {
    const int32_t b = int32_t(1u << shift);
    return last_slice_in_box(k, {{(i >> shift) * b, (j >> shift) * b, (l >> shift) * b}, {b, b, b}});
  }
  // The same for any box whose ends lie within a brick of the largest level of the texture's edges (the
  // rounding bound below assumes it): EmptySpace::empty_cube's.
  uint32_t last_slice_in_box(uint32_t k, const TexelBox& box) const;

 private:
  // Per axis: whether t moves along the ray (by more than 10⁻⁴ texel over all slices; if not, t0 stands for
  // every slice, with 10⁻⁴ more margin); 1/dt; the interval's ends (L + B·edge)·inv + c for the lower and the
  // upper end (edge 0 or 1 and c depend on the sign of dt).
  std::array<double, 3> t0_{}, eps_{}, inv_{}, lo_edge_{}, lo_c_{}, hi_edge_{}, hi_c_{};
  std::array<bool, 3> moves_{};
  double delta_ = 0;
  uint32_t slices_ = 0;
};

// Per tile of kTile × kTile pixels, a range of slices outside which every sample of every pixel of the tile
// that is inside the volume has its first taps in an empty brick: the renderer starts each pixel's loop at the
// first and ends it at the last, instead of jumping through the empty space in front of and behind what is
// visible. From the finest bricks that are not empty: the samples whose first taps can fall in such a brick
// have texel coordinates t in the brick widened by a texel and a half either way (taps, clamping and the fp32
// error, which the margin bounds: SliceGeometry::coord_error), and the pixels and slices of those t are,
// through the affine map (fx, fy, k) → t of BrickRay::Frame, a parallelepiped: its bounding box over pixels and
// slices is what each tile it meets takes into its range.
class OccupiedSlices {
 public:
  static constexpr uint32_t kTile = 4;
  OccupiedSlices(const EmptySpace& empty, const SliceGeometry& g, const BrickRay::Frame& map, uint32_t width,
                 uint32_t height);
  SliceRange at(uint32_t px, uint32_t py) const { return tiles_[size_t(py / kTile) * tiles_x_ + px / kTile]; }

 private:
  uint32_t tiles_x_ = 0;
  std::vector<SliceRange> tiles_;
};

// Inline: it runs once per empty sample.
inline uint32_t BrickRay::last_slice_in_box(uint32_t k, const TexelBox& box) const {
  double lo = -1e300, hi = double(slices_) - 1;
  for (int a = 0; a < 3; ++a) {
    const double first = double(box.first[size_t(a)]), edge = double(box.edge[size_t(a)]);
    if (!moves_[a]) {
      const double e = eps_[a] + 1e-4;
      if (t0_[a] < first + 0.5 + e || t0_[a] > first + edge + 0.5 - e) return k;
      continue;
    }
    lo = std::max(lo, (first + edge * lo_edge_[a]) * inv_[a] + lo_c_[a]);
    hi = std::min(hi, (first + edge * hi_edge_[a]) * inv_[a] + hi_c_[a]);
  }
  // ceil(lo + δ) <= k + 1 and floor(hi − δ) > k, without rounding calls: for an integer n, ceil(x) <= n
  // exactly when x <= n, and floor(x) > k exactly when x >= k + 1; then hi − δ is in [1, slices), where
  // the conversion's truncation is floor.
  const double last = hi - delta_;
  if (!(lo + delta_ <= double(k) + 1) || !(last >= double(k) + 1)) return k;
  return uint32_t(last);
}

}  // namespace pvtc::reference
