// SSIM, the structural similarity index of Wang, Bovik, Sheikh and Simoncelli (IEEE TIP 13(4), 2004), as
// SPEC §9 fixes it: per channel on values in [0,255] (compare/metrics.h's LSB unit), an 11×11 Gaussian window
// of σ = 1.5 (weights exp(−k²/2σ²), k = −5..5, normalised to sum 1, applied separably), K1 = 0.01,
// K2 = 0.03, L = 255, C1 = (K1·L)², C2 = (K2·L)², population (not sample) variances.
//   SSIM(p) = (2·μa·μb + C1)(2·σab + C2) / ((μa² + μb² + C1)(σa² + σb² + C2))
// Border handling: only *valid* windows count — the mean is over the centres p whose whole window lies
// inside the image, (W−10)·(H−10) of them; no padding enters. This is exactly scikit-image's
// structural_similarity(gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255),
// which filters with reflection and then crops 5 pixels off each side before averaging.
#pragma once

#include "compare/image.h"

namespace pvtc::compare {

inline constexpr int kSsimRadius = 5;  // window 2·5+1 = 11 (scikit-image: int(3.5·σ + 0.5))
inline constexpr double kSsimSigma = 1.5;
inline constexpr double kSsimK1 = 0.01;
inline constexpr double kSsimK2 = 0.03;
inline constexpr double kSsimPeak = 255.0;

// True when the image has at least one valid window (both sides ≥ 11).
bool ssim_defined(int width, int height);

// Mean SSIM of channel c of two images of the same size; NaN when !ssim_defined.
double ssim_channel(const ConstImageView& a, const ConstImageView& b, int c);

}  // namespace pvtc::compare
