// The exact filter model: exact weights, no quantisation, in double precision. No driver row follows it (the
// rows' filter models are fixed8_filter.h, float32_filter.h and the bounds of filter_bounds.h, named after
// FilterModel's values): it is what the ideal renderer uses and what a driver filtering in float would
// approach; results are in 8-bit units (0..255) so they compare directly with the fixed-point model.
#pragma once

#include <array>

#include "reference/texel.h"

namespace pvtc::reference {

using FloatTexel = std::array<double, 4>;

// Per axis u = s · size − 0.5, i0 = floor(u), w = u − i0, taps wrapped as for the fixed-point model.
FloatTexel sample_linear_1d_float(const TextureView& t, double s, Wrap wrap);
FloatTexel sample_bilinear_float(const TextureView& t, double s, double tc, uint32_t layer, Wrap wrap);
FloatTexel sample_trilinear_float(const TextureView& t, double s, double tc, double r, Wrap wrap);

}  // namespace pvtc::reference
