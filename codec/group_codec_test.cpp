#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <tbb/global_control.h>

#include "codec/block_decode.h"
#include "codec/group_codec.h"
#include "codec/metrics.h"

using namespace pvtc;

namespace {
// Three smooth, different steps of a small volume (a moving blob plus a little noise).
std::vector<std::vector<uint8_t>> smooth_steps(Extent3 e, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<uint8_t>> s(3, std::vector<uint8_t>(e.voxels()));
  for (int t = 0; t < 3; ++t)
    for (uint32_t z = 0; z < e.z; ++z)
      for (uint32_t y = 0; y < e.y; ++y)
        for (uint32_t x = 0; x < e.x; ++x) {
          const double d = std::hypot(x - 6.0 - t, y - 5.0, z - 2.0);
          s[t][e.index(x, y, z)] = uint8_t(std::clamp(220.0 * std::exp(-d * d / 30.0) + rng() % 9, 0.0, 255.0));
        }
  return s;
}
std::vector<std::span<const uint8_t>> spans(const std::vector<std::vector<uint8_t>>& s) { return {s.begin(), s.end()}; }
}  // namespace

TEST_CASE("encoding is deterministic for any thread count", "[codec][group]") {
  const Extent3 e{37, 22, 5};
  const auto steps = smooth_steps(e, 7);
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (Quality q : {Quality::Fast, Quality::High}) {
      EncodeOptions opt;
      opt.format = f;
      opt.quality = q;
      std::vector<uint8_t> one, two;
      {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = encode_group(opt, e, spans(steps));
      }
      {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = encode_group(opt, e, spans(steps));
      }
      CHECK(one.size() == *group_bytes(f, e));
      CHECK(one == two);
    }
}

TEST_CASE("a group of non-multiple-of-4 size decodes to the right texels, padding replicated", "[codec][group]") {
  // A checkerboard of 0 and 255 in all three steps: every block holds at most two exact endpoint colours,
  // so the decode is exact, and the padding texels must equal the replicated last row/column.
  const Extent3 e{5, 6, 2};
  std::vector<std::vector<uint8_t>> steps(3, std::vector<uint8_t>(e.voxels()));
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x)
        for (int t = 0; t < 3; ++t) steps[t][e.index(x, y, z)] = ((x + y + z + t) & 1) ? 255 : 0;
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (const auto& prof : kProfiles) {
      EncodeOptions opt;
      opt.format = f;
      opt.profile = prof.profile;
      const auto payload = encode_group(opt, e, spans(steps));
      const auto texels = decode_group_texels(f, e, payload, prof.profile);
      const Extent3 pe = padded_extent(f, e);
      REQUIRE(pe == Extent3{8, 8, 2});
      for (uint32_t z = 0; z < pe.z; ++z)
        for (uint32_t y = 0; y < pe.y; ++y)
          for (uint32_t x = 0; x < pe.x; ++x) {
            const uint64_t src = e.index(std::min(x, e.x - 1), std::min(y, e.y - 1), z);
            const Rgba8& t = texels[pe.index(x, y, z)];
            const uint8_t got[3] = {t.r, t.g, t.b};
            for (int c = 0; c < 3; ++c) {
              const int v = f == Format::EPVTC ? std::clamp(got[c] + t.a / 17 - 7, 0, 255) : got[c];
              REQUIRE(v == steps[c][src]);
            }
          }
      DecodeOptions d;
      d.profile = prof.profile;
      CHECK(decode_group(f, e, payload, d) == steps);
    }
}

TEST_CASE("group round trip: PVTC and E-PVTC decode close to the original; E-PVTC corrects", "[codec][group]") {
  const Extent3 e{16, 12, 4};
  const auto steps = smooth_steps(e, 9);
  EncodeOptions opt;
  opt.format = Format::PVTC;
  DecodeOptions d;
  const auto pvtc = decode_group(Format::PVTC, e, encode_group(opt, e, spans(steps)), d);
  opt.format = Format::EPVTC;
  const auto epayload = encode_group(opt, e, spans(steps));
  const auto epvtc = decode_group(Format::EPVTC, e, epayload, d);
  d.apply_ccc = false;
  const auto plain = decode_group(Format::EPVTC, e, epayload, d);
  ErrorStats sp, se, sn;
  for (int c = 0; c < 3; ++c) {
    sp += compare_voxels(steps[c], pvtc[c]);
    se += compare_voxels(steps[c], epvtc[c]);
    sn += compare_voxels(steps[c], plain[c]);
  }
  CHECK(sp.psnr() > 30);
  CHECK(se.psnr() > sp.psnr());
  CHECK(se.sse <= sn.sse);
  CHECK_THROWS_AS(decode_group(Format::PVTC, e, std::vector<uint8_t>(3), d), std::invalid_argument);
}
