// eq. 4.7: with exact weights, filter-then-correct equals correct-then-filter wherever no texel is clamped;
// 8-bit lerps differ by their rounding only.
#include "reference/linearity.h"

#include <random>

#include <catch2/catch.hpp>

#include "codec/block_decode.h"
#include "codec/group_codec.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using namespace pvtc::reference;

TEST_CASE("filtering and the CCC commute under float filtering, up to 8-bit rounding under fixed point",
          "[reference][linearity]") {
  const Extent3 e{13, 10, 7};
  std::mt19937 rng(5);
  std::vector<std::vector<uint8_t>> steps(3, std::vector<uint8_t>(e.voxels()));
  // Smooth data in 60..200 (plus a little noise), which DXT keeps far from 0 and 255: no corrected texel
  // is clamped.
  for (size_t t = 0; t < steps.size(); ++t)
    for (uint32_t z = 0; z < e.z; ++z)
      for (uint32_t y = 0; y < e.y; ++y)
        for (uint32_t x = 0; x < e.x; ++x)
          steps[t][e.index(x, y, z)] = uint8_t(60 + 8 * x + 5 * y + 3 * z + 4 * t + rng() % 5);
  const std::vector<std::span<const uint8_t>> spans(steps.begin(), steps.end());
  EncodeOptions opt;
  opt.format = Format::EPVTC;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  const auto payload = encode_group(opt, e, spans);
  const auto texels = decode_group_texels(Format::EPVTC, e, payload, DecodeProfile::Llvmpipe);
  SceneParams p;
  p.rotation_deg = {20, 35, 10};
  p.width = p.height = 32;
  const Scene s = make_scene(e, {}, transfer_preset("fire"), p);
  for (uint32_t channel = 0; channel < 3; ++channel) {
    const LinearityReport r = measure_linearity(s, e, texels, channel);
    CHECK(r.fixed8.samples > 1000);
    CHECK(r.float_model.samples == r.fixed8.samples);
    CHECK(r.float_model.max < 1e-9);
    // Three 8-bit lerps each way, each within half an LSB of exact: |difference| <= 3 (+ alpha's 3/17).
    CHECK(r.fixed8.max <= 3.0 + 3.0 / 17 + 1e-9);
    CHECK(r.fixed8.max > 0);
  }
}
