// Precision as data (dEQP style): how one implementation turns a coordinate into taps and weights and
// how it rounds each lerp. The fixed-point filter (fixed8_filter.h) is parameterised by it, so the
// same code models llvmpipe exactly and can bracket a driver whose arithmetic is not public.
#pragma once

#include <cstdint>
#include <string_view>

namespace pvtc::reference {

// How fp32(s · size · 2^bits) becomes an integer.
enum class CoordRounding : uint8_t { NearestEven = 0, Floor = 1 };
// How w·(b − a) / 2^bits is rounded inside one lerp.
enum class LerpRounding : uint8_t {
  HalfUp = 0,  // a + ((w·(b − a) + 2^(bits−1)) >> bits), llvmpipe
  Floor = 1,   // a + ((w·(b − a)) >> bits)
};

struct FilterPrecision {
  std::string_view name;
  uint32_t weight_bits;  // sub-texel precision of the interpolation weight (D3D11 minimum: 8)
  CoordRounding coord_rounding;
  LerpRounding lerp_rounding;
  // Allowed deviation of a filtered channel from any result reachable with some weight inside the
  // weight-quantisation interval (filter_bounds.h); 0 for a model that must match bit for bit.
  uint32_t color_threshold_lsb;
  bool bit_exact;  // whether a driver claiming this model must match it exactly
  // REPEAT on a non-power-of-two axis wraps the float coordinate first (fract(s) · size), as llvmpipe's
  // lp_build_coord_repeat_npot_linear_int does, instead of wrapping the integer taps.
  bool npot_repeat_fract = false;
};

// llvmpipe (Mesa 22.3, gallivm lp_bld_sample_aos.c), verified by the probes (SPEC §7).
inline constexpr FilterPrecision kLlvmpipeFilter{"llvmpipe", 8,   CoordRounding::NearestEven, LerpRounding::HalfUp, 0,
                                                 true,       true};
// What D3D11 guarantees and NVIDIA/AMD are reported to use (8 sub-texel bits), rounding not public:
// checked within bounds, 2 LSB beyond any reachable weight (SPEC §7, "Other drivers").
inline constexpr FilterPrecision kD3D11MinimumFilter{
    "d3d11-minimum", 8, CoordRounding::NearestEven, LerpRounding::HalfUp, 2, false, false};

inline constexpr FilterPrecision kFilterPrecisions[] = {kLlvmpipeFilter, kD3D11MinimumFilter};

}  // namespace pvtc::reference
