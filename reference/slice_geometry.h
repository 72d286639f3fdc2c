// Where each fragment of each slice samples the volume (SPEC §6), computed once on the CPU and shared by
// both renderers so that no triangle set-up, varying interpolation or fused multiply-add decides a pixel.
//
// World space: the volume box centred at the origin, size W = (X·sx, Y·sy, Z·sz); normalised volume
// coordinate v = world / W + 0.5 (texel centres at (i + 0.5) / X). The view rotates the volume by
// R = Rz(γ)·Ry(β)·Rx(α) (rotation_deg = (α, β, γ)); the viewer looks along −Z of eye space. Orthographic: the
// bounding sphere (radius ρ = |W|/2) fills the shorter viewport side at scale 1. Slices are planes of
// constant eye depth d_k = −ρ + (k + 0.5)·2ρ/n, k = 0 (farthest) .. n − 1, drawn in that order.
// A fragment at gl_FragCoord (fx, fy) = (px + 0.5, py + 0.5) of slice k samples
//     v = (base_k + fx·du) + fy·dv           (fp32, each operation rounded, never fused)
// with base_k, du, dv rounded to fp32 from double, and is discarded unless every component is in [0, 1].
// Each component of base_k is the rounding of a double expression monotone in k (every operation in it is
// monotone, and so is rounding), hence monotone in k itself, and so is v at a fixed pixel: the slices a pixel
// samples inside the volume are consecutive (the reference's pixel loop relies on it; slice_geometry_test).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/scene.h"

namespace pvtc::reference {

using Vec3f = std::array<float, 3>;

struct SliceFrame {
  Vec3f base;  // v at fx = fy = 0
};

struct SliceGeometry {
  std::vector<SliceFrame> slices;          // back to front
  Vec3f du, dv;                            // v per pixel along x and y (the same for every slice)
  std::array<double, 9> rotation;          // R, row-major: eye = R · world
  double radius = 0;                       // ρ, world units
  double half_width = 0, half_height = 0;  // eye-space half extents of the viewport
  // Per axis, a bound on |fp32 v − v| over every slice and pixel of the viewport, where v is the affine
  // function of (k, fx, fy) through base_0, base_{n−1}, du and dv in double: the two fp32 bases' rounding
  // and four rounded operations, each within 2^−24 of a magnitude M = max |base| + width·|du| + height·|dv|.
  std::array<double, 3> coord_error{};
};

SliceGeometry slice_geometry(const Scene& scene);

// The affine model's step in v per slice along each axis, in double, through the first and last slice's fp32
// bases (0 for a single slice): what coord_error bounds the fp32 samples' distance from, and what every
// per-pixel slice range and brick jump intersects.
inline std::array<double, 3> slice_step(const SliceGeometry& g) {
  const double n = double(g.slices.size());
  std::array<double, 3> dk{};
  for (size_t a = 0; a < 3; ++a)
    dk[a] = n > 1 ? (double(g.slices.back().base[a]) - g.slices.front().base[a]) / (n - 1) : 0.0;
  return dk;
}

// The shader's arithmetic, operation for operation.
inline Vec3f volume_coordinate(const SliceFrame& s, const Vec3f& du, const Vec3f& dv, uint32_t px, uint32_t py) {
  const float fx = float(px) + 0.5f, fy = float(py) + 0.5f;
  Vec3f v;
  for (int a = 0; a < 3; ++a) {
    const float x = fx * du[a];
    const float y = fy * dv[a];
    const float sx = s.base[a] + x;
    v[a] = sx + y;
  }
  return v;
}

inline bool inside_volume(const Vec3f& v) {
  for (float c : v)
    if (!(c >= 0.0f && c <= 1.0f)) return false;
  return true;
}

}  // namespace pvtc::reference
