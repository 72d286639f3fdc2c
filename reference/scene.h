// The scene description shared by both renderers (SPEC §6, §8): what to draw and how, with every choice
// that decides a pixel. The GL path and the reference renderer take the same Scene and must produce the
// same RGBA8 image on llvmpipe.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "codec/profile.h"
#include "codec/volume.h"
#include "reference/transfer_function.h"
#include "reference/transfer_table.h"

namespace pvtc::reference {

enum class FramebufferFormat : uint8_t { RGBA8 = 0, RGBA16F = 1, RGBA32F = 2 };
std::string_view to_string(FramebufferFormat f);
std::optional<FramebufferFormat> parse_framebuffer_format(std::string_view name);  // "rgba8", "rgba16f", "rgba32f"

// How the 2D-array path interpolates between layers (SPEC §6).
enum class LayerInterpolation : uint8_t {
  Fixed8 = 0,  // the 8-bit fixed-point weights of hardware trilinear, in integers: equals a 3D fetch
  Float = 1,   // a plain float mix()
};
inline constexpr NameEntry<LayerInterpolation> kLayerInterpolationNames[] = {{LayerInterpolation::Fixed8, "fixed8"},
                                                                             {LayerInterpolation::Float, "float"}};
std::string_view to_string(LayerInterpolation l);
std::optional<LayerInterpolation> parse_layer_interpolation(std::string_view name);  // by kLayerInterpolationNames

struct Scene {
  Extent3 volume;                               // voxels
  Spacing3 spacing;                             // distance between voxel centres, per axis
  std::array<double, 3> rotation_deg{0, 0, 0};  // view rotation about X, then Y, then Z, degrees
  double scale = 1.0;                  // orthographic zoom: 1 fits the volume's bounding sphere into the viewport
  uint32_t width = 512, height = 512;  // the pixels drawn: the viewport, or its region
  // The viewport the view is framed for, and where in it the drawn region lies (pixels from its bottom-left
  // corner): the whole viewport unless SceneParams::region names a part (pvtc reduce, --region).
  uint32_t view_width = 512, view_height = 512, region_x = 0, region_y = 0;
  uint32_t slices = 0;     // view-aligned slices; make_scene() resolves 0 to default_slice_count()
  TransferTable transfer;  // premultiplied, opacity-corrected for the slice spacing (make_scene())
  FramebufferFormat framebuffer = FramebufferFormat::RGBA8;
  LayerInterpolation layers = LayerInterpolation::Fixed8;
  CccFormula ccc = CccFormula::Exact;
  uint32_t step = 0;  // animation step to render

  std::string to_string() const;
};

// What a user chooses; make_scene() derives the rest.
struct SceneParams {
  std::array<double, 3> rotation_deg{0, 0, 0};
  double scale = 1.0;
  uint32_t width = 512, height = 512;
  uint32_t slices = 0;  // 0: default_slice_count()
  FramebufferFormat framebuffer = FramebufferFormat::RGBA8;
  LayerInterpolation layers = LayerInterpolation::Fixed8;
  CccFormula ccc = CccFormula::Exact;
  uint32_t step = 0;
  // Draw only this rectangle of the viewport: x, y from its bottom-left corner (GL's order), width, height;
  // width 0: the whole viewport. The view stays framed for the whole viewport, so its pixels sample the rays
  // of the same pixels of the whole frame.
  std::array<uint32_t, 4> region{0, 0, 0, 0};
};

// The volume's diagonal in voxels, rounded up: every voxel is crossed by a slice in every orientation.
uint32_t default_slice_count(Extent3 volume);

// The distance between slices over Δs₀, the smallest voxel spacing (the length the transfer function's
// opacity is defined for): slices span the bounding-sphere diameter of the volume in world units.
double slice_spacing_ratio(Extent3 volume, Spacing3 spacing, uint32_t slices);

// Validates (UsageError naming the bad field), resolves the slice count, and tabulates, opacity-corrects
// and premultiplies the transfer function.
Scene make_scene(Extent3 volume, Spacing3 spacing, const TransferFunction& tf, const SceneParams& params);

}  // namespace pvtc::reference
