// The ideal renderer (SPEC §8): what the slice renderers approximate, without quantisation
// anywhere. It reads the original (uncompressed, even float) voxels, filters them trilinearly in double,
// evaluates the transfer function between its control points (not the 8-bit table), corrects opacity with
// the same formula as the table, α' = 1 − (1 − α)^(Δs/Δs₀), and composites premultiplied colour in double.
// Two integrations: exactly the scene's slices (the same planes the GL path draws, in double), or ray
// marching along each pixel's view ray at a fine step.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/volume.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"

namespace pvtc::reference {

enum class IdealIntegration : uint8_t {
  Slices = 0,    // the scene's view-aligned slices, back to front
  RayMarch = 1,  // samples every `march_step` along the ray from where it enters the box to where it leaves
};
inline constexpr NameEntry<IdealIntegration> kIdealIntegrationNames[] = {{IdealIntegration::Slices, "slices"},
                                                                         {IdealIntegration::RayMarch, "march"}};

struct IdealOptions {
  IdealIntegration integration = IdealIntegration::Slices;
  double march_step = 0.25;  // RayMarch: the step in units of Δs₀, the smallest voxel spacing
};

// The transfer function at the (continuous) 8-bit value v: linear between control points, constant outside,
// straight colour and alpha for Δs₀, in [0, 1].
std::array<double, 4> evaluate_transfer(const TransferFunction& tf, double v);

// width × height premultiplied RGBA in [0, 1], row 0 at the bottom, 4 doubles a pixel. `step` is one step
// of the original data (scene.volume voxels); `range` maps its values to the 8-bit scale the transfer
// function is defined on (v8 = 255 · (x − min) / (max − min); the container's recorded range).
std::vector<double> render_ideal(const Scene& scene, const TransferFunction& tf, std::span<const float> step,
                                 const ValueRange& range, const IdealOptions& opt = {});

// Rounds an ideal image to RGBA8 as an output conversion would: clamp(round(x · 255)).
std::vector<uint8_t> to_rgba8(const std::vector<double>& rgba);

}  // namespace pvtc::reference
