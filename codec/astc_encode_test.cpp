#include <catch2/catch.hpp>

#include <cmath>

#include <astcenc.h>
#include <tbb/global_control.h>

#include "codec/astc_decode.h"
#include "codec/astc_encode.h"
#include "codec/astc_footprints.h"
#include "codec/group_codec.h"
#include "tests/support/noisy_blob.h"

using namespace pvtc;

namespace {
// `n` different steps: a blob moving along x, with noise of 8 levels.
std::vector<std::vector<uint8_t>> blob_steps(Extent3 e, uint32_t n, uint32_t seed) {
  std::vector<std::vector<uint8_t>> s;
  for (uint32_t t = 0; t < n; ++t) s.push_back(test::noisy_blob(e, seed + t, {0.4 + 0.05 * t, 0.5, 0.5, 1.6, 8}));
  return s;
}
std::vector<std::span<const uint8_t>> spans(const std::vector<std::vector<uint8_t>>& s) { return {s.begin(), s.end()}; }

// The test's own padding: every step copied to `to`, the last column, row and layer repeated.
std::vector<std::vector<uint8_t>> replicate(const std::vector<std::vector<uint8_t>>& s, Extent3 e, Extent3 to) {
  std::vector<std::vector<uint8_t>> out(s.size(), std::vector<uint8_t>(to.voxels()));
  for (size_t t = 0; t < s.size(); ++t)
    for (uint32_t z = 0; z < to.z; ++z)
      for (uint32_t y = 0; y < to.y; ++y)
        for (uint32_t x = 0; x < to.x; ++x)
          out[t][to.index(x, y, z)] = s[t][e.index(std::min(x, e.x - 1), std::min(y, e.y - 1), std::min(z, e.z - 1))];
  return out;
}

// astcenc's own decode of a payload (the library's reference decoder, LDR, 8 bits), RGBA per texel of the
// padded extent: the oracle, apart from the project's decoder.
std::vector<uint8_t> astcenc_decode(Format f, Extent3 e, std::span<const uint8_t> payload) {
  const FormatInfo& info = format_info(f);
  astcenc_config config{};
  REQUIRE(astcenc_config_init(ASTCENC_PRF_LDR, info.block.x, info.block.y, info.block.z, ASTCENC_PRE_FAST,
                              ASTCENC_FLG_DECOMPRESS_ONLY, &config) == ASTCENC_SUCCESS);
  astcenc_context* ctx = nullptr;
  REQUIRE(astcenc_context_alloc(&config, 1, &ctx) == ASTCENC_SUCCESS);
  const Extent3 p = padded_extent(f, e);
  std::vector<uint8_t> rgba(p.voxels() * 4);
  std::vector<void*> slices(p.z);
  for (uint32_t z = 0; z < p.z; ++z) slices[z] = rgba.data() + size_t(z) * p.x * p.y * 4;
  astcenc_image image{p.x, p.y, p.z, ASTCENC_TYPE_U8, slices.data()};
  const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
  const auto rc = astcenc_decompress_image(ctx, payload.data(), payload.size(), &image, &identity, 0);
  astcenc_context_free(ctx);
  REQUIRE(rc == ASTCENC_SUCCESS);
  return rgba;
}

double psnr_of(const std::vector<uint8_t>& rgba, Extent3 p, const std::vector<std::vector<uint8_t>>& s, Extent3 e) {
  double se = 0;
  for (size_t t = 0; t < s.size(); ++t)
    for (uint32_t z = 0; z < e.z; ++z)
      for (uint32_t y = 0; y < e.y; ++y)
        for (uint32_t x = 0; x < e.x; ++x) {
          const double d = double(rgba[p.index(x, y, z) * 4 + t]) - s[t][e.index(x, y, z)];
          se += d * d;
        }
  return 10 * std::log10(255.0 * 255.0 / (se / double(e.voxels() * s.size())));
}
}  // namespace

TEST_CASE("astc encoding is the same bytes for any thread count", "[codec][astc]") {
  const Extent3 e{23, 17, 7};
  for (Format f : {Format::Astc5x5Rgba, Format::Astc4x4Rgb, Format::Astc3x3x3Rgba}) {
    const auto steps = blob_steps(e, format_info(f).steps_per_group, 3);
    std::vector<uint8_t> one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = astc::encode_group(f, Quality::Fast, e, spans(steps));
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 4);
      two = astc::encode_group(f, Quality::Fast, e, spans(steps));
    }
    CHECK(one.size() == *group_bytes(f, e));
    CHECK(one == two);
  }
}

TEST_CASE("astc groups pad to whole blocks by replicating the last column, row and layer", "[codec][astc]") {
  // A size that is a multiple of no footprint here: the payload must equal the payload of the volume the
  // test pads itself (astcenc codes every block on its own, so equal texels give equal blocks).
  const Extent3 e{13, 11, 5};
  for (Format f :
       {Format::Astc5x5Rgba, Format::Astc6x5Rgb, Format::Astc8x8Rgba, Format::Astc4x4x3Rgb, Format::Astc6x6x6Rgba}) {
    CAPTURE(to_string(f));
    const Extent3 p = padded_extent(f, e);
    const Footprint b = format_info(f).block;
    REQUIRE(p.x % b.x == 0);
    REQUIRE(p.y % b.y == 0);
    REQUIRE(p.z % b.z == 0);
    CHECK(p.z == (b.z == 1 ? e.z : (e.z + b.z - 1) / b.z * b.z));
    const auto steps = blob_steps(e, format_info(f).steps_per_group, 11);
    const auto padded = replicate(steps, e, p);
    CHECK(astc::encode_group(f, Quality::Fast, e, spans(steps)) ==
          astc::encode_group(f, Quality::Fast, p, spans(padded)));
  }
}

TEST_CASE("astc groups of 3 and 4 steps decode near their steps, alpha 255 with 3", "[codec][astc]") {
  const Extent3 e{19, 14, 6};
  for (Format f : {Format::Astc4x4Rgb, Format::Astc4x4Rgba, Format::Astc5x5Rgba, Format::Astc4x4x4Rgb}) {
    CAPTURE(to_string(f));
    const uint32_t n = format_info(f).steps_per_group;
    const auto steps = blob_steps(e, n, 5);
    EncodeOptions opt;
    opt.format = f;
    const auto payload = encode_group(opt, e, spans(steps));  // through the codec's one entry point
    REQUIRE(payload.size() == *group_bytes(f, e));
    const Extent3 p = padded_extent(f, e);
    const auto rgba = astcenc_decode(f, e, payload);
    // The steps carry noise of 8 levels; a step read from the wrong channel or texel would be under 20 dB.
    CHECK(psnr_of(rgba, p, steps, e) > 32.0);
    if (n == 3)
      for (size_t i = 0; i < p.voxels(); ++i) REQUIRE(rgba[4 * i + 3] == 255);
  }
}

TEST_CASE("astc presets: more effort, no worse", "[codec][astc]") {
  const Extent3 e{24, 24, 3};
  const auto steps = blob_steps(e, 4, 9);
  const Format f = Format::Astc6x6Rgba;
  const Extent3 p = padded_extent(f, e);
  const double fast = psnr_of(astcenc_decode(f, e, astc::encode_group(f, Quality::Fast, e, spans(steps))), p, steps, e);
  const double high = psnr_of(astcenc_decode(f, e, astc::encode_group(f, Quality::High, e, spans(steps))), p, steps, e);
  CHECK(high >= fast - 0.05);
  CHECK(astc::encoder_preset_name(Quality::High) == "medium");
  CHECK(astc::encoder_effort(Quality::Max) == ASTCENC_PRE_THOROUGH);
}

TEST_CASE("astc encode refuses a wrong step count or a non-astc format", "[codec][astc]") {
  const Extent3 e{4, 4, 1};
  const auto steps = blob_steps(e, 3, 1);
  CHECK_THROWS_WITH(astc::encode_group(Format::Astc4x4Rgba, Quality::Fast, e, spans(steps)),
                    Catch::Contains("3 steps for astc-4x4-rgba"));
  CHECK_THROWS_WITH(astc::encode_group(Format::PVTC, Quality::Fast, e, spans(steps)), Catch::Contains("not ASTC"));
  EncodeOptions opt;
  opt.format = Format::Astc4x4Rgba;
  CHECK_THROWS_WITH(encode_group(opt, e, spans(steps)), Catch::Contains("groups hold 4 steps, got 3"));
}

TEST_CASE("astc footprint names", "[codec][astc]") {
  CHECK(footprint_name({5, 5, 1}) == "5x5");
  CHECK(footprint_name({6, 6, 5}) == "6x6x5");
  CHECK(parse_astc_footprint("12x10") == Footprint{12, 10, 1});
  CHECK(parse_astc_footprint("4x4x4") == Footprint{4, 4, 4});
  CHECK_FALSE(parse_astc_footprint("4x4x1"));  // a 2D footprint is written WxH
  CHECK_FALSE(parse_astc_footprint("7x7"));
  CHECK_FALSE(parse_astc_footprint("5x5 "));
  size_t astc_rows = 0;
  for (const auto& info : kFormats)
    if (is_astc(info.format)) {
      ++astc_rows;
      CHECK(astc_format(*parse_astc_footprint(footprint_name(info.block)), info.steps_per_group) == info.format);
    }
  CHECK(astc_rows == 48);
}

TEST_CASE("astc groups decode as their profile's model decodes them, padding dropped", "[codec][astc]") {
  const Extent3 e{17, 13, 5};
  for (Format f :
       {Format::Astc4x4Rgb, Format::Astc5x5Rgba, Format::Astc12x12Rgba, Format::Astc3x3x3Rgb, Format::Astc6x5x5Rgba}) {
    CAPTURE(to_string(f));
    const uint32_t n = format_info(f).steps_per_group;
    const auto steps = blob_steps(e, n, 21);
    EncodeOptions opt;
    opt.format = f;
    opt.quality = Quality::Fast;
    const auto payload = encode_group(opt, e, spans(steps));
    const Extent3 p = padded_extent(f, e);
    const auto by_astcenc = astcenc_decode(f, e, payload);
    for (const auto& prof : kProfiles) {
      CAPTURE(prof.name);
      // astcenc itself where the profile names its model; else the project's block decoder over the padded
      // image (astc_decode_test checks each model's rule against astcenc), so the group's channels and
      // padding are what is tested here
      std::vector<uint8_t> rgba = by_astcenc;
      if (prof.astc_model != astc::Model::Astcenc)
        astc::decode_image(payload, format_info(f).block, p.x, p.y, p.z, prof.astc_model, rgba);
      DecodeOptions d;
      d.profile = prof.profile;
      const auto got = decode_group(f, e, payload, d);
      REQUIRE(got.size() == n);
      for (uint32_t c = 0; c < n; ++c)
        for (uint32_t z = 0; z < e.z; ++z)
          for (uint32_t y = 0; y < e.y; ++y)
            for (uint32_t x = 0; x < e.x; ++x) REQUIRE(got[c][e.index(x, y, z)] == rgba[p.index(x, y, z) * 4 + c]);
    }
  }
}

TEST_CASE("astc group decode is the same bytes for any thread count", "[codec][astc]") {
  const Extent3 e{40, 31, 6};
  const auto steps = blob_steps(e, 4, 2);
  EncodeOptions opt;
  opt.format = Format::Astc6x6Rgba;
  opt.quality = Quality::Fast;
  const auto payload = encode_group(opt, e, spans(steps));
  std::vector<std::vector<uint8_t>> one, many;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = decode_group(opt.format, e, payload, {});
  }
  many = decode_group(opt.format, e, payload, {});
  CHECK(one == many);
  std::vector<uint8_t> short_payload(payload.begin(), payload.end() - 16);
  CHECK_THROWS_WITH(decode_group(opt.format, e, short_payload, {}), Catch::Contains("needs"));
}
