// The CPU reference renderer (SPEC §8): the same view-aligned slices as the GL path, every pixel computed
// with the stage models of reference/, bit for bit equal to the GL slice renderer on llvmpipe
// (docs/reference.md). Per pixel and slice: volume coordinate (slice_geometry.h) → inside test → filtered
// fetch (hardware trilinear for raw; bilinear per layer + 8-bit fixed-point or float layer interpolation for
// PVTC / E-PVTC) → E-PVTC correction after filtering → transfer-function lookup → premultiplied "over".
// Parallel over image tiles (TBB); every pixel is a pure function of its inputs, so the image does not
// depend on the thread count or the tile order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "codec/format.h"
#include "codec/profile.h"
#include "codec/rgba8.h"
#include "codec/volume.h"
#include "reference/driver_model.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

// The texels the per-sample code reads (sample_fetch.h), not owned: raw voxels (one byte per voxel at the
// true extent), or for PVTC / E-PVTC the step's channel and the CCC alpha of every texel at the padded
// extent, interleaved. A view of FrameVolume::texels, of a raw payload, or of the buffer render_frame
// decodes a FrameGroup into (where only the blocks the frame reads hold texels).
struct FrameTexels {
  Format format = Format::Raw;
  Extent3 extent;         // true size
  Extent3 texture;        // the texture's size: extent for raw, padded_extent() otherwise
  uint32_t channels = 1;  // bytes per texel: 1 (raw, PVTC) or 2 (E-PVTC: channel, alpha)
  const uint8_t* data = nullptr;
};

// The texels one frame samples, every one decoded.
struct FrameVolume {
  Format format = Format::Raw;
  Extent3 extent;         // true size
  Extent3 texture;        // the texture's size: extent for raw, padded_extent() otherwise
  uint32_t channels = 1;  // bytes per texel in `texels`: 1 (raw, PVTC) or 2 (E-PVTC: channel, alpha)
  std::vector<uint8_t> texels;

  FrameTexels view() const { return {format, extent, texture, channels, texels.data()}; }
};

// One group's payload as read from the file and the step to draw, for render_frame to decode only what the
// frame reads (docs/reference.md, "Decode on demand"), under the options' model.decode: the same image as
// render_frame(frame_volume_group(..., model.decode)).
struct FrameGroup {
  Format format = Format::Raw;
  Extent3 extent;
  std::span<const uint8_t> payload;  // group_bytes(format, extent) bytes
  uint32_t channel = 0;              // the step within the group
};

// A raw volume (extent.voxels() bytes).
FrameVolume frame_volume_raw(Extent3 extent, std::span<const uint8_t> voxels);
// Step `channel` of a group's decoded texels (decode_group_texels(), padded_extent(format, extent) many).
FrameVolume frame_volume_texels(Format format, Extent3 extent, std::span<const Rgba8> texels, uint32_t channel);
// Decodes a group payload under `profile` (the driver's decoder; llvmpipe's for bit-exactness there).
FrameVolume frame_volume_group(Format format, Extent3 extent, std::span<const uint8_t> payload, uint32_t channel,
                               DecodeProfile profile);

// How each pixel finds the slices whose sample lies inside the volume. Every method then applies the
// shader's exact inside test, so they give identical images; they differ in speed only.
enum class SliceRangeMethod : uint8_t {
  All = 0,       // every slice (what the GL path does: one fragment per slice and pixel)
  Analytic = 1,  // the ray's entry and exit through the box, in double, widened by a proven error margin
  Embree = 2,    // the same from an Embree ray query against the box (reference/embree_range.h)
};
inline constexpr NameEntry<SliceRangeMethod> kSliceRangeNames[] = {
    {SliceRangeMethod::Analytic, "analytic"}, {SliceRangeMethod::Embree, "embree"}, {SliceRangeMethod::All, "all"}};

// Which loop draws a frame's pixels under the fixed8 pipeline (docs/reference.md, "The packet loop"). Scalar
// is the model, a pixel at a time; the packet loops draw eight pixels of a row per slice in SIMD lanes, the
// same bytes and the same RenderStats (renderer_test.cpp). Frames the packet loop does not draw (the float32
// pipeline, float layer interpolation, a defect in the fetch, texels of 2 GiB or more) take the scalar loop
// whatever is asked.
enum class PixelLoop : uint8_t {
  Best = 0,    // the fastest this CPU runs: Avx2, else Sse2, else Scalar
  Scalar = 1,  // the model
  Sse2 = 2,    // x86-64 baseline: two 4-lane registers
  Avx2 = 3,    // where the CPU has AVX2: one 8-lane register, hardware gathers
};
inline constexpr NameEntry<PixelLoop> kPixelLoopNames[] = {
    {PixelLoop::Best, "best"}, {PixelLoop::Scalar, "scalar"}, {PixelLoop::Sse2, "sse2"}, {PixelLoop::Avx2, "avx2"}};
std::string_view to_string(PixelLoop loop);
std::optional<PixelLoop> parse_pixel_loop(std::string_view name);
std::vector<std::string> pixel_loop_names();  // in the enum's order
// Whether this build and CPU run `loop` (Best and Scalar always do).
bool pixel_loop_available(PixelLoop loop);
// Best resolved to a concrete loop; any other unchanged.
PixelLoop resolve_pixel_loop(PixelLoop loop);

// What one frame's loop did (RenderOptions::stats): the slices it looked at and what became of them.
struct RenderStats {
  uint64_t samples_tested = 0;      // samples inside the volume that were looked at (not those jumped over)
  uint64_t samples_filtered = 0;    // of those, filtered, looked up and blended
  std::array<uint64_t, 3> jumps{};  // of those, found in an empty brick of each level (empty_space.h)
  // render_frame(FrameGroup) of PVTC / E-PVTC: the blocks (4×4 texels of one layer) it decoded, of all.
  uint64_t blocks_decoded = 0, blocks = 0;
};

// Wall-clock milliseconds of render_frame's stages (RenderOptions::timings): the empty-space tables, the
// texel decode (render_frame(FrameGroup) only) and the pixel loop.
struct RenderTimings {
  double empty_space_ms = 0, decode_ms = 0, render_ms = 0;
};

struct RenderOptions {
  SliceRangeMethod range = SliceRangeMethod::Analytic;
  // Skips samples whose every tap lies in a brick whose values can only reach transfer-function entries
  // that are all (0, 0, 0, 0): blending zero leaves the destination unchanged, so the image is the same
  // (reference/empty_space.h).
  bool skip_empty = true;
  RenderStats* stats = nullptr;  // if set, filled in (for tests and the benchmark)
  // Whose arithmetic the frame follows (driver_model.h): the decode (render_frame(FrameGroup) decodes under
  // model.decode; a FrameVolume's caller decoded it, frame_volume_group), the filter with the row's defects,
  // the blend and the output conversion. The row's filter and blend pick the pipeline together
  // (pipeline.h): a row none draws is UnsupportedError.
  DriverModel model = kDriverModels[0];
  RenderTimings* timings = nullptr;  // if set, filled in
  PixelLoop loop = PixelLoop::Best;  // UnsupportedError if not pixel_loop_available()
};

// A slice index range [first, last) of scene slices (back to front).
struct SliceRange {
  uint32_t first = 0, last = 0;
};

// Conservative per-pixel slice ranges from the box, in double: contains every slice whose fp32 sample
// is inside; a range with first >= last means none.
class AnalyticSliceRanges {
 public:
  explicit AnalyticSliceRanges(const SliceGeometry& g);
  SliceRange operator()(uint32_t px, uint32_t py) const;

 private:
  std::array<double, 3> base_, dk_, inv_dk_, du_, dv_, margin_;
  uint32_t slices_;
};

// Whether softpipe's colour tile cache holds every tile of a width × height framebuffer at once (no two
// tiles share a slot), the condition under which the float32 blend model is exact.
bool float_tiles_resident(uint32_t width, uint32_t height);
// UnsupportedError unless render_frame can draw frames of this size under `model` bit for bit: a pipeline
// draws its stages (pipeline.h), and a float framebuffer's tiles all stay resident.
void check_renders(const DriverModel& model, uint32_t width, uint32_t height);

// width × height RGBA8 pixels, row 0 at the bottom (as SliceRenderer::render returns them). The volume's
// extent must be the scene's; only FramebufferFormat::RGBA8 is offered (UnsupportedError otherwise).
std::vector<uint8_t> render_frame(const Scene& scene, const FrameVolume& volume, const RenderOptions& opt = {});
// The same frame from a group's payload. Raw: the payload is sampled in place. PVTC / E-PVTC: the
// empty-space tables are built from the blocks' palettes and codes (codec/block_range.h), and only the blocks
// that a sample outside the empty bricks can read are decoded (in parallel), under group.profile; with
// skipping off or a model that does not skip (Float32), every block. The bytes equal
// render_frame(scene, frame_volume_group(group...), opt).
std::vector<uint8_t> render_frame(const Scene& scene, const FrameGroup& group, const RenderOptions& opt = {});

}  // namespace pvtc::reference
