#include "reference/transfer_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/fixed8_filter.h"

namespace pvtc::reference {

Texel transfer_lookup(const TransferTable& t, float s, const FilterPrecision& p) {
  return sample_linear_1d(view_of(t), s, Wrap::ClampToEdge, p);
}

TransferTable opacity_correct(const TransferTable& straight, double ratio) {
  if (!(ratio > 0) || !std::isfinite(ratio))
    throw std::invalid_argument("opacity correction: the spacing ratio must be positive and finite");
  TransferTable out = straight;
  for (auto& e : out) {
    const double a = e[3] / 255.0;
    const double corrected = 1.0 - std::pow(1.0 - a, ratio);
    e[3] = uint8_t(std::lround(std::clamp(corrected, 0.0, 1.0) * 255.0));
  }
  return out;
}

TransferTable premultiply(const TransferTable& straight) {
  TransferTable out = straight;
  for (auto& e : out)
    for (int c = 0; c < 3; ++c) e[c] = uint8_t(std::lround(e[c] * double(e[3]) / 255.0));
  return out;
}

}  // namespace pvtc::reference
