// Probes of the filtered fetches: bilinear RGBA8 2D, trilinear R8 3D, the 1D transfer-function lookup.
#include <cmath>
#include <cstdio>
#include <random>

#include "codec/block_decode.h"
#include "gpu/gl_error.h"
#include "gpu/gl_objects.h"
#include "gpu/probe.h"
#include "gpu/probe_inputs.h"
#include "gpu/sample_pass.h"
#include "reference/filter_bounds.h"
#include "reference/fixed_point_filter.h"
#include "reference/float_filter.h"
#include "reference/float_sampler.h"
#include "reference/transfer_table.h"

namespace pvtc::gpu {
namespace {

using reference::Texel;
using reference::TextureView;
using reference::Wrap;

std::vector<uint8_t> random_bytes(size_t n, std::mt19937_64& rng) {
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = uint8_t(rng());
  return v;
}

void set_sampling(GLuint tex, GLenum target, GLenum filter, Wrap wrap) {
  const GLint w = wrap == Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  texture_parameter(tex, target, GL_TEXTURE_MIN_FILTER, GLint(filter));
  texture_parameter(tex, target, GL_TEXTURE_MAG_FILTER, GLint(filter));
  texture_parameter(tex, target, GL_TEXTURE_WRAP_S, w);
  texture_parameter(tex, target, GL_TEXTURE_WRAP_T, w);
  texture_parameter(tex, target, GL_TEXTURE_WRAP_R, w);
  texture_parameter(tex, target, GL_TEXTURE_MAX_LEVEL, 0);
}

const char* wrap_name(Wrap w) { return w == Wrap::Repeat ? "repeat" : "clamp_to_edge"; }

std::string coord_text(const std::array<float, 4>& c, int n) {
  char buf[128];
  if (n == 1)
    std::snprintf(buf, sizeof buf, "s = %.9g", c[0]);
  else if (n == 2)
    std::snprintf(buf, sizeof buf, "(s, t) = (%.9g, %.9g)", c[0], c[1]);
  else
    std::snprintf(buf, sizeof buf, "(s, t, r) = (%.9g, %.9g, %.9g)", c[0], c[1], c[2]);
  return buf;
}

// A float32 filter result as the float32 row reads it back: softpipe's output conversion.
Texel read_back(const reference::ColorF& c) { return reference::to_unorm8_two_step(c); }

Texel rounded(const reference::FloatTexel& f) {
  Texel t;
  for (int c = 0; c < 4; ++c) t[c] = uint8_t(std::lround(f[c]));
  return t;
}

// One 2D RGBA8 case: random texels, random coordinates, driver vs model.
void bilinear_case(ProbeResult& result, uint32_t w, uint32_t h, GLenum filter, Wrap wrap, const ProbeOptions& opt,
                   std::mt19937_64& rng, bool with_float_contrast) {
  const std::vector<uint8_t> texels = random_bytes(size_t(w) * h * 4, rng);
  Texture tex = create_texture(GL_TEXTURE_2D);
  texture_storage(tex.get(), GL_TEXTURE_2D, GL_RGBA8, w, h);
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  texture_image(tex.get(), GL_TEXTURE_2D, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  set_sampling(tex.get(), GL_TEXTURE_2D, filter, wrap);

  const auto s = probe_coordinates(w, opt.samples, rng);
  const auto t = probe_coordinates(h, opt.samples, rng);
  SamplePass pass;
  pass.declarations = "uniform sampler2D u_tex;\n";
  pass.body = "  o_color = textureLod(u_tex, in0.xy, 0.0);";
  for (uint32_t i = 0; i < opt.samples; ++i) pass.inputs.push_back({s[i], t[i], 0, 0});
  pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_2D); };
  const auto got = run_sample_pass(pass);

  const TextureView view{texels.data(), 4, w, h, 1};
  const std::string base = "rgba8 " + std::to_string(w) + "x" + std::to_string(h) + " " +
                           (filter == GL_LINEAR ? "linear " : "nearest ") + wrap_name(wrap);
  // softpipe's float32 model is known for GL_LINEAR with CLAMP_TO_EDGE, the renderers' only case.
  const bool float_model = filter == GL_LINEAR && wrap == Wrap::ClampToEdge;
  CaseRecorder model(base + " vs fixed8 model", "fixed8");
  CaseRecorder model_f32(base + " vs float32 model", "float32");
  CaseRecorder contrast(base + " vs exact float, rounded", "");
  CaseRecorder bounds(base + " vs d3d11-minimum bounds", std::string(kBoundsModel));
  for (uint32_t i = 0; i < opt.samples; ++i) {
    const auto describe = [&] { return coord_text(pass.inputs[i], 2); };
    if (filter == GL_LINEAR) {
      model.add(got[i], reference::sample_bilinear(view, s[i], t[i], 0, wrap), describe);
      bounds.add(got[i], reference::linear_filter_bounds(view, 2, s[i], t[i], 0, 0, wrap).clamp(got[i]), describe);
      if (float_model) model_f32.add(got[i], read_back(reference::sample_bilinear_f32(view, s[i], t[i], 0)), describe);
      if (with_float_contrast)
        contrast.add(got[i], rounded(reference::sample_bilinear_float(view, s[i], t[i], 0, wrap)), describe);
    } else {
      model.add(got[i], reference::sample_nearest(view, s[i], t[i], 0, wrap), describe);
    }
  }
  result.cases.push_back(model.finish());
  if (float_model) result.cases.push_back(model_f32.finish());
  if (with_float_contrast) result.cases.push_back(contrast.finish());
  if (filter == GL_LINEAR) result.cases.push_back(bounds.finish());
}

// Bilinear filtering of a DXT1 or DXT3 2D texture of random blocks: the model filters the texels decoded
// under profile llvmpipe (SPEC §7: decode first, then the same 8-bit filter).
void s3tc_bilinear_case(ProbeResult& result, bool dxt3, const ProbeOptions& opt, std::mt19937_64& rng) {
  constexpr uint32_t w = 20, h = 12;  // 5 x 3 blocks
  const uint32_t bytes = dxt3 ? 16 : 8;
  const std::vector<uint8_t> blocks = random_bytes(size_t(w / 4) * (h / 4) * bytes, rng);
  // The texels each row's decoder gives: fixed8 is llvmpipe's row, float32 softpipe's.
  const auto decode = [&](DecodeProfile profile) {
    std::vector<uint8_t> texels(size_t(w) * h * 4);
    Rgba8 out[16];
    for (uint32_t b = 0; b < (w / 4) * (h / 4); ++b) {
      if (dxt3)
        decode_bc2_block(blocks.data() + b * bytes, profile, out);
      else
        decode_bc1_block(blocks.data() + b * bytes, profile, out);
      for (uint32_t i = 0; i < 16; ++i) {
        const uint32_t x = (b % (w / 4)) * 4 + i % 4, y = (b / (w / 4)) * 4 + i / 4;
        uint8_t* p = texels.data() + (size_t(y) * w + x) * 4;
        p[0] = out[i].r, p[1] = out[i].g, p[2] = out[i].b, p[3] = out[i].a;
      }
    }
    return texels;
  };
  const std::vector<uint8_t> texels = decode(reference::driver_model("llvmpipe").decode);
  const std::vector<uint8_t> texels_f32 = decode(reference::driver_model("softpipe").decode);
  const GLenum internal = dxt3 ? 0x83F2 : 0x83F0;  // GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGB_S3TC_DXT1_EXT
  Texture tex = create_texture(GL_TEXTURE_2D);
  texture_storage(tex.get(), GL_TEXTURE_2D, internal, w, h);
  compressed_texture_image(tex.get(), GL_TEXTURE_2D, w, h, 1, internal, blocks.size(), blocks.data());
  set_sampling(tex.get(), GL_TEXTURE_2D, GL_LINEAR, Wrap::ClampToEdge);
  const auto s = probe_coordinates(w, opt.samples, rng);
  const auto t = probe_coordinates(h, opt.samples, rng);
  SamplePass pass;
  pass.declarations = "uniform sampler2D u_tex;\n";
  pass.body = "  o_color = textureLod(u_tex, in0.xy, 0.0);";
  for (uint32_t i = 0; i < opt.samples; ++i) pass.inputs.push_back({s[i], t[i], 0, 0});
  pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_2D); };
  const auto got = run_sample_pass(pass);
  const TextureView view{texels.data(), 4, w, h, 1}, view_f32{texels_f32.data(), 4, w, h, 1};
  const std::string base = std::string(dxt3 ? "dxt3" : "dxt1") + " 20x12 linear clamp_to_edge";
  CaseRecorder model(base + " vs fixed8 model (llvmpipe decode)", "fixed8");
  CaseRecorder model_f32(base + " vs float32 model (ideal decode)", "float32");
  for (uint32_t i = 0; i < opt.samples; ++i) {
    const auto describe = [&] { return coord_text(pass.inputs[i], 2); };
    model.add(got[i], reference::sample_bilinear(view, s[i], t[i], 0, Wrap::ClampToEdge), describe);
    model_f32.add(got[i], read_back(reference::sample_bilinear_f32(view_f32, s[i], t[i], 0)), describe);
  }
  result.cases.push_back(model.finish());
  result.cases.push_back(model_f32.finish());
}

}  // namespace

ProbeResult probe_bilinear(GlContext& ctx, const ProbeOptions& opt) {
  ProbeResult r =
      new_result("bilinear", "RGBA8 GL_TEXTURE_2D via textureLod into an RGBA8 FBO", reference::Stage::Filter);
  std::mt19937_64 rng(opt.seed);
  bilinear_case(r, 13, 7, GL_LINEAR, Wrap::ClampToEdge, opt, rng, true);
  bilinear_case(r, 16, 8, GL_LINEAR, Wrap::Repeat, opt, rng, false);
  bilinear_case(r, 13, 7, GL_LINEAR, Wrap::Repeat, opt, rng, false);
  bilinear_case(r, 13, 7, GL_NEAREST, Wrap::ClampToEdge, opt, rng, false);
  bilinear_case(r, 13, 7, GL_NEAREST, Wrap::Repeat, opt, rng, false);
  if (ctx.info().has_extension("GL_EXT_texture_compression_s3tc")) {
    s3tc_bilinear_case(r, false, opt, rng);
    s3tc_bilinear_case(r, true, opt, rng);
  } else {
    r.notes.push_back("no GL_EXT_texture_compression_s3tc: the DXT1/DXT3 filtering cases were not run");
  }
  settle(r, {"fixed8", "float32"});
  return r;
}

ProbeResult probe_trilinear(GlContext&, const ProbeOptions& opt) {
  ProbeResult r = new_result("trilinear", "R8 GL_TEXTURE_3D via textureLod, GL_LINEAR", reference::Stage::Filter);
  std::mt19937_64 rng(opt.seed + 1);
  struct Shape {
    uint32_t w, h, d;
    Wrap wrap;
  };
  for (const Shape shape :
       {Shape{20, 17, 13, Wrap::ClampToEdge}, Shape{16, 8, 4, Wrap::Repeat}, Shape{20, 17, 13, Wrap::Repeat}}) {
    const uint32_t w = shape.w, h = shape.h, d = shape.d;
    const Wrap wrap = shape.wrap;
    const std::vector<uint8_t> voxels = random_bytes(size_t(w) * h * d, rng);
    Texture tex = create_texture(GL_TEXTURE_3D);
    texture_storage(tex.get(), GL_TEXTURE_3D, GL_R8, w, h, d);
    PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
    texture_image(tex.get(), GL_TEXTURE_3D, w, h, d, GL_RED, GL_UNSIGNED_BYTE, voxels.data());
    set_sampling(tex.get(), GL_TEXTURE_3D, GL_LINEAR, wrap);
    const auto s = probe_coordinates(w, opt.samples, rng, -0.3f, 1.3f);
    const auto t = probe_coordinates(h, opt.samples, rng, -0.3f, 1.3f);
    const auto q = probe_coordinates(d, opt.samples, rng, -0.3f, 1.3f);
    SamplePass pass;
    pass.declarations = "uniform sampler3D u_tex;\n";
    pass.body = "  o_color = textureLod(u_tex, in0.xyz, 0.0);";
    for (uint32_t i = 0; i < opt.samples; ++i) pass.inputs.push_back({s[i], t[i], q[i], 0});
    pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_3D); };
    const auto got = run_sample_pass(pass);
    const TextureView view{voxels.data(), 1, w, h, d};
    const std::string base =
        "r8 " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d) + " linear " + wrap_name(wrap);
    const bool float_model = wrap == Wrap::ClampToEdge;
    CaseRecorder model(base + " vs fixed8 model", "fixed8");
    CaseRecorder model_f32(base + " vs float32 model", "float32");
    for (uint32_t i = 0; i < opt.samples; ++i) {
      const auto describe = [&] { return coord_text(pass.inputs[i], 3); };
      model.add(got[i], reference::sample_trilinear(view, s[i], t[i], q[i], wrap), describe);
      if (float_model)
        model_f32.add(got[i], read_back(reference::sample_trilinear_f32(view, s[i], t[i], q[i])), describe);
    }
    CaseRecorder bounds(base + " vs d3d11-minimum bounds", std::string(kBoundsModel));
    for (uint32_t i = 0; i < opt.samples; ++i)
      bounds.add(got[i], reference::linear_filter_bounds(view, 3, s[i], t[i], q[i], 0, wrap).clamp(got[i]),
                 [&] { return coord_text(pass.inputs[i], 3); });
    r.cases.push_back(model.finish());
    if (float_model) r.cases.push_back(model_f32.finish());
    r.cases.push_back(bounds.finish());
  }
  settle(r, {"fixed8", "float32"});
  return r;
}

ProbeResult probe_transfer(GlContext&, const ProbeOptions& opt) {
  ProbeResult r =
      new_result("transfer", "256-entry RGBA8 GL_TEXTURE_1D, GL_LINEAR, CLAMP_TO_EDGE", reference::Stage::Transfer);
  std::mt19937_64 rng(opt.seed + 2);
  reference::TransferTable table;
  for (auto& e : table)
    for (auto& c : e) c = uint8_t(rng());
  Texture tex = create_texture(GL_TEXTURE_1D);
  texture_storage(tex.get(), GL_TEXTURE_1D, GL_RGBA8, reference::kTransferTableSize);
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  texture_image(tex.get(), GL_TEXTURE_1D, reference::kTransferTableSize, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                table.data()->data());
  set_sampling(tex.get(), GL_TEXTURE_1D, GL_LINEAR, Wrap::ClampToEdge);
  // Every 8-bit voxel value as the shader sees it (k · fp32(1/255)), then random coordinates.
  std::vector<float> s;
  for (int k = 0; k < 256; ++k) s.push_back(float(k) * (1.0f / 255.0f));
  const auto more = probe_coordinates(reference::kTransferTableSize, opt.samples, rng, -0.2f, 1.2f);
  s.insert(s.end(), more.begin(), more.end());
  SamplePass pass;
  pass.declarations = "uniform sampler1D u_tex;\n";
  pass.body = "  o_color = textureLod(u_tex, in0.x, 0.0);";
  for (float x : s) pass.inputs.push_back({x, 0, 0, 0});
  pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_1D); };
  const auto got = run_sample_pass(pass);
  CaseRecorder model("rgba8 256 linear clamp_to_edge vs fixed8 model", "fixed8");
  CaseRecorder model_f32("rgba8 256 linear clamp_to_edge vs float32 model", "float32");
  for (size_t i = 0; i < s.size(); ++i) {
    const auto describe = [&] { return coord_text(pass.inputs[i], 1); };
    model.add(got[i], reference::transfer_lookup(table, s[i]), describe);
    model_f32.add(got[i], read_back(reference::transfer_lookup_f32(table.data(), int32_t(table.size()), s[i])),
                  describe);
  }
  r.cases.push_back(model.finish());
  r.cases.push_back(model_f32.finish());
  settle(r, {"fixed8", "float32"});
  return r;
}

}  // namespace pvtc::gpu
