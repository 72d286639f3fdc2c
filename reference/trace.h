// One pixel of the CPU reference renderer, sample by sample (pvtc trace): for every slice whose sample lies
// inside the volume, back to front, where it sampled, what it read, the value the transfer function saw and
// the destination after blending, under any driver model the reference draws (llvmpipe's fixed-point
// arithmetic, softpipe's float arithmetic with its defects). The arithmetic is render_frame()'s (the same
// ShaderSampler and pipeline, sample_fetch.h and pipeline.h), so the final colour equals its pixel
// (trace_test.cpp). Given the original step's 8-bit voxels, it also says what each sample would have been
// from them and how much each sample's error moves the final colour.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"
#include "reference/texel.h"

namespace pvtc::reference {

using Texel3 = std::array<int32_t, 3>;

struct TraceSample {
  uint32_t slice = 0;  // scene slice index (0: farthest)
  Vec3f v{};           // normalised volume coordinate, fp32 as the shader computes it
  // The 8 taps (x, y, layer) into the texture (padded extent for PVTC / E-PVTC): layer z.i0 then z.i1, each
  // (i0, j0), (i1, j0), (i0, j1), (i1, j1); and the weights of the second tap along x, y, z as fractions
  // (fixed8 filter and layer weights: w/256 exactly; float32: the fp32 weight).
  std::array<Texel3, 8> taps{};
  std::array<float, 3> weights{};
  // The texels the taps read: the taps themselves, except where a defect of the model moved one (raw).
  std::array<Texel3, 8> reads{};
  bool defect = false;  // a defect of the model moved a tap of this sample (reads != taps)
  // PVTC / E-PVTC: to8 of the filtered channel of layers i0 and i1, then of their alpha (255 for PVTC),
  // and with fixed8 layers the 8-bit layer interpolation (what the slice shader's readout holds).
  std::array<uint8_t, 4> filtered{};
  uint32_t interpolated = 0;
  // The block (bx, by, bz) holding the tap with the largest weight (per axis the tap whose weight is
  // ≥ 128/256), in the format's footprint (4×4×1 for BC1/BC2; bz is the layer for 2D footprints). For raw
  // volumes this is the 4×4 block an S3TC encoding of the same extent would use.
  Texel3 block{};
  float value = 0;  // what the transfer function is looked up at (filtered, E-PVTC: corrected), 1.0 = 255
  Texel tf{};       // the premultiplied transfer-function colour fetched at `value`, as the output writes it
  Texel dst{};      // the destination after blending this sample, as the framebuffer would hold it
  // With original data only.
  float original_value = 0;  // the same sample from the original 8-bit voxels, raw (hardware trilinear) model
  Texel original_tf{};
  // render_frame's final colour minus the final colour when this sample alone takes its original value (and
  // TF entry), per channel: the error this sample's value adds to the pixel, all other samples as rendered.
  // (Blending is not linear, so these need not add up to final_colour − original_colour.)
  std::array<int32_t, 4> contribution{};
};

struct PixelTrace {
  uint32_t px = 0, py = 0;
  std::string model;                 // the driver model traced (DriverModel::describe)
  std::vector<TraceSample> samples;  // back to front
  Texel final_colour{};              // equals render_frame()'s pixel (px, py)
  bool has_original = false;
  Texel original_colour{};  // every sample from the original voxels (the raw model of the step)
};

// Traces pixel (px, py) (row 0 at the bottom) of render_frame(scene, volume) with RenderOptions::model =
// `model` (`volume` decoded under model.decode by the caller). `original`, if not empty, is the rendered
// step's original 8-bit voxels (scene.volume.voxels() bytes), drawn under the same model. Throws
// std::invalid_argument for a pixel outside the viewport or mismatched sizes, UnsupportedError for a model
// the reference does not draw.
PixelTrace trace_pixel(const Scene& scene, const FrameVolume& volume, uint32_t px, uint32_t py,
                       std::span<const uint8_t> original = {}, const DriverModel& model = kDriverModels[0]);

}  // namespace pvtc::reference
