#include <catch2/catch.hpp>

#include "request/encode_request.h"
#include "request/raw_request.h"
#include "request/render_request.h"

using namespace pvtc;
using namespace pvtc::request;

namespace {

std::string as_flag(std::string_view field, std::string_view value) {
  return "--" + std::string(field) + (value.empty() ? "" : " " + std::string(value));
}

// The message of the FieldError `f` throws, in the CLI's words (without its -f and snake-case rules).
template <typename F>
std::string field_error(F&& f) {
  try {
    f();
  } catch (const FieldError& e) {
    return e.spelled(as_flag);
  }
  return "no error";
}

}  // namespace

TEST_CASE("an encode request's defaults are the encoder's", "[request]") {
  const EncodeOptions o = encode_options(EncodeRequest{});
  const EncodeOptions d;
  CHECK(o.format == d.format);
  CHECK(o.quality == d.quality);
  CHECK(o.profile == d.profile);
  CHECK(o.ccc == d.ccc);
  CHECK(o.even_precision == d.even_precision);
  CHECK(stage1(EncodeRequest{}) == Stage1::None);
}

TEST_CASE("an encode request's words come from the tables", "[request]") {
  EncodeRequest r{"epvtc", "max", "amd", "thesis", "best", false};  // format, quality, profile, ccc, lzo
  const EncodeOptions o = encode_options(r);
  CHECK(o.format == Format::EPVTC);
  CHECK(o.quality == Quality::Max);
  CHECK(o.profile == DecodeProfile::Amd);
  CHECK(o.ccc == CccFormula::Thesis);
  CHECK(stage1(r) == Stage1::Lzo1x999);
  r.profile = "s3tc";
  CHECK(field_error([&] { encode_options(r); }) ==
        "--profile must be ideal, llvmpipe, nvidia, amd or intel, not 's3tc'");
  r.lzo = "lzo1x-1";  // a file's name, not an effort
  CHECK(field_error([&] { stage1(r); }) == "--lzo must be none, fast or best, not 'lzo1x-1'");
}

TEST_CASE("an astc request's footprint and steps pick the table's format", "[request][astc]") {
  EncodeRequest r;
  r.format = "astc";
  CHECK(encode_options(r).format == Format::Astc5x5Rgba);  // the defaults: 5x5, 4 steps
  r.footprint = "4x4";
  r.group_steps = 3;
  CHECK(encode_options(r).format == Format::Astc4x4Rgb);
  r.footprint = "6x6x6";
  CHECK(encode_options(r).format == Format::Astc6x6x6Rgb);
  r.footprint = "7x7";
  CHECK(field_error([&] { encode_options(r); }) ==
        "--footprint must be an ASTC footprint, 4x4, 5x4, 5x5, 6x5, 6x6, 8x5, 8x6, 8x8, 10x5, 10x6, 10x8, 10x10, "
        "12x10, 12x12, 3x3x3, 4x3x3, 4x4x3, 4x4x4, 5x4x4, 5x5x4, 5x5x5, 6x5x5, 6x6x5 or 6x6x6, not '7x7'");
  r.footprint = "5x5";
  r.group_steps = 2;
  CHECK(field_error([&] { encode_options(r); }) ==
        "--group_steps must be 3 (steps in R, G, B) or 4 (R, G, B, A) for astc, not 2");
  r.format = "pvtc";  // the astc fields do not apply to the other formats
  CHECK(encode_options(r).format == Format::PVTC);
}

TEST_CASE("a raw layout's words", "[request]") {
  RawRequest r;
  r.extent = "4x5x6";
  r.type = "int16";
  r.spacing = "1,1,2.5";
  const io::RawLayout raw = raw_layout(r);
  CHECK(raw.extent == Extent3{4, 5, 6});
  CHECK(raw.type == VoxelType::I16);
  CHECK(raw.spacing == Spacing3{1, 1, 2.5});
  r.type = "int8";
  CHECK(field_error([&] { raw_layout(r); }) ==
        "--raw_type must be uint8, int16, uint16, float32 or float64, not 'int8'");
  r.extent = "4x5";
  CHECK(field_error([&] { raw_layout(r); }) == "--raw_extent wants XxYxZ (e.g. 128x128x128), not '4x5'");
  r.extent.clear();
  CHECK(field_error([&] { raw_layout(r); }) == "a raw input needs --raw_extent XxYxZ");
}

TEST_CASE("a render request's words and the checks between them", "[request]") {
  RenderRequest r;
  const RenderChoice c = choose(r);
  CHECK(c.renderer == Renderer::Gl);
  CHECK(c.texture == Texture::Array);
  CHECK(c.range == reference::SliceRangeMethod::Analytic);
  CHECK(c.loop == reference::PixelLoop::Best);
  CHECK(c.ideal == reference::IdealIntegration::Slices);
  CHECK(r.scene.tf == reference::kDefaultTransferFunction);
  r.pixel_loop = "neon";
  CHECK(field_error([&] { choose(r); }) == "--pixel_loop must be best, scalar, sse2 or avx2, not 'neon'");
  r.pixel_loop = "scalar";
  r.renderer = "reference";
  CHECK(choose(r).loop == reference::PixelLoop::Scalar);
  r.texture = "vtc";
  CHECK(field_error([&] { choose(r); }) ==
        "--texture vtc applies to --renderer gl only (the reference models the 2D-array path)");
  r.texture = "array";
  r.renderer = "ideal";
  r.without_defects = true;
  CHECK(field_error([&] { choose(r); }) ==
        "--without_defects applies to --renderer reference only (the driver draws its defects)");
}

TEST_CASE("a size is WIDTHxHEIGHT", "[request]") {
  CHECK(parse_size("640x480") == std::pair<uint32_t, uint32_t>{640, 480});
  CHECK(field_error([] { parse_size("640x0"); }) == "--size must be WIDTHxHEIGHT, e.g. 512x512 (got '640x0')");
  CHECK(field_error([] { parse_size("640x480x"); }) == "--size must be WIDTHxHEIGHT, e.g. 512x512 (got '640x480x')");
}
