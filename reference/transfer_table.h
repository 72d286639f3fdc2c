// The 256-entry RGBA8 transfer-function table both renderers sample (SPEC §6): a GL_TEXTURE_1D with
// GL_LINEAR and CLAMP_TO_EDGE, modelled by the fixed-point filter; its opacity is corrected for the
// actual slice spacing once, on the CPU, and its colour premultiplied, so that both renderers composite
// the same table with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
#pragma once

#include <array>

#include "reference/filter_precision.h"
#include "reference/texel.h"

namespace pvtc::reference {

inline constexpr uint32_t kTransferTableSize = 256;
using TransferTable = std::array<Texel, kTransferTableSize>;

inline TextureView view_of(const TransferTable& t) { return {t.data()->data(), 4, kTransferTableSize, 1, 1}; }

// The table fetched at normalised coordinate s (the 8-bit voxel value v is looked up at v · fp32(1/255),
// i.e. the filtered value as the shader sees it).
Texel transfer_lookup(const TransferTable& t, float s, const FilterPrecision& p = kLlvmpipeFilter);

// α' = 1 − (1 − α)^ratio with ratio = Δs/Δs₀ (slice spacing over the spacing the table was made for),
// computed in double and rounded to nearest; colour channels unchanged. ratio > 0.
TransferTable opacity_correct(const TransferTable& straight, double ratio);

// Straight to premultiplied colour: c' = round(c · α / 255) with the table's (already corrected) α.
TransferTable premultiply(const TransferTable& straight);

}  // namespace pvtc::reference
