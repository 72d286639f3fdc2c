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
#include "reference/exact_filter.h"
#include "reference/fast_taps.h"
#include "reference/filter_bounds.h"
#include "reference/fixed8_filter.h"
#include "reference/float32_filter.h"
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

// Where a sample's taps fall under a clamp_to_edge rule, per axis "x 31-32": the fixed8 rule's
// (RNE(s · size · 256) − 128) or the float32 rule's (floor(s · size − 0.5)).
std::string taps_text(const std::array<float, 4>& c, const uint32_t* size, int n, bool float_rule) {
  static const char* axis[] = {"x", "y", "z"};
  std::string out = "taps";
  for (int a = 0; a < n; ++a) {
    int32_t i0, i1;
    if (float_rule) {
      const reference::FloatTaps t = reference::float_taps_clamp(c[size_t(a)], int32_t(size[a]));
      i0 = t.i0, i1 = t.i1;
    } else {
      const reference::Taps t = reference::clamp_taps(c[size_t(a)], float(size[a]) * 256.0f, int32_t(size[a]));
      i0 = t.i0, i1 = t.i1;
    }
    out += std::string(a ? ", " : " ") + axis[a] + " " + std::to_string(i0) + "-" + std::to_string(i1);
  }
  return out;
}

std::string with_defects_text(reference::DefectSet d) { return " with defect " + d.names(); }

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
  CaseRecorder model(base + " vs fixed8 model", reference::FilterModel::Fixed8);
  CaseRecorder model_f32(base + " vs float32 model", reference::FilterModel::Float32);
  CaseRecorder contrast(base + " vs exact float, rounded", std::nullopt);
  CaseRecorder bounds(base + " vs d3d11-minimum bounds", reference::FilterModel::Bounds);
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
  CaseRecorder model(base + " vs fixed8 model (llvmpipe decode)", reference::FilterModel::Fixed8);
  CaseRecorder model_f32(base + " vs float32 model (ideal decode)", reference::FilterModel::Float32);
  for (uint32_t i = 0; i < opt.samples; ++i) {
    const auto describe = [&] { return coord_text(pass.inputs[i], 2); };
    model.add(got[i], reference::sample_bilinear(view, s[i], t[i], 0, Wrap::ClampToEdge), describe);
    model_f32.add(got[i], read_back(reference::sample_bilinear_f32(view_f32, s[i], t[i], 0)), describe);
  }
  result.cases.push_back(model.finish());
  result.cases.push_back(model_f32.finish());
}

// The 2D arrays the slice renderer samples (SPEC §6): RGBA8, DXT1 or DXT3 GL_TEXTURE_2D_ARRAY, sampled at an
// integer layer, the coordinates straddling the texel edges at multiples of 16, 32, 64 and 128 (half of the
// samples) or anywhere in the texture. The models filter the texels each row's decoder gives.
void array_case(ProbeResult& result, const char* kind, uint32_t w, uint32_t h, uint32_t layers, const ProbeOptions& opt,
                std::mt19937_64& rng) {
  const bool rgba8 = std::string_view(kind) == "rgba8", dxt3 = std::string_view(kind) == "dxt3";
  const uint32_t bytes = dxt3 ? 16 : 8, bw = w / 4, bh = h / 4;
  std::vector<uint8_t> data = random_bytes(rgba8 ? size_t(w) * h * layers * 4 : size_t(bw) * bh * layers * bytes, rng);
  const auto decode = [&](DecodeProfile profile) {
    if (rgba8) return data;
    std::vector<uint8_t> texels(size_t(w) * h * layers * 4);
    Rgba8 out[16];
    for (uint32_t b = 0; b < bw * bh * layers; ++b) {
      if (dxt3)
        decode_bc2_block(data.data() + size_t(b) * bytes, profile, out);
      else
        decode_bc1_block(data.data() + size_t(b) * bytes, profile, out);
      const uint32_t layer = b / (bw * bh), in = b % (bw * bh);
      for (uint32_t i = 0; i < 16; ++i) {
        const uint32_t x = (in % bw) * 4 + i % 4, y = (in / bw) * 4 + i / 4;
        uint8_t* p = texels.data() + ((size_t(layer) * h + y) * w + x) * 4;
        p[0] = out[i].r, p[1] = out[i].g, p[2] = out[i].b, p[3] = out[i].a;
      }
    }
    return texels;
  };
  const std::vector<uint8_t> texels = decode(reference::driver_model("llvmpipe").decode);
  const std::vector<uint8_t> texels_f32 = decode(reference::driver_model("softpipe").decode);
  const GLenum internal = rgba8 ? GL_RGBA8 : dxt3 ? 0x83F2 : 0x83F0;  // GL_COMPRESSED_RGBA_S3TC_DXT3/DXT1_EXT
  Texture tex = create_texture(GL_TEXTURE_2D_ARRAY);
  texture_storage(tex.get(), GL_TEXTURE_2D_ARRAY, internal, w, h, layers);
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  if (rgba8)
    texture_image(tex.get(), GL_TEXTURE_2D_ARRAY, w, h, layers, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  else
    compressed_texture_image(tex.get(), GL_TEXTURE_2D_ARRAY, w, h, layers, internal, data.size(), data.data());
  set_sampling(tex.get(), GL_TEXTURE_2D_ARRAY, GL_LINEAR, Wrap::ClampToEdge);
  const uint32_t half = opt.samples / 2;
  auto s = probe_coordinates(w, opt.samples - half, rng, -0.3f, 1.3f);
  auto t = probe_coordinates(h, opt.samples - half, rng, -0.3f, 1.3f);
  const auto sb = boundary_coordinates(w, half, rng), tb = boundary_coordinates(h, half, rng);
  s.insert(s.end(), sb.begin(), sb.end());
  t.insert(t.end(), tb.begin(), tb.end());
  std::uniform_int_distribution<uint32_t> pick_layer(0, layers - 1);
  SamplePass pass;
  pass.declarations = "uniform sampler2DArray u_tex;\n";
  pass.body = "  o_color = textureLod(u_tex, in0.xyz, 0.0);";
  for (uint32_t i = 0; i < opt.samples; ++i) pass.inputs.push_back({s[i], t[i], float(pick_layer(rng)), 0});
  pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_2D_ARRAY); };
  const auto got = run_sample_pass(pass);
  const TextureView view{texels.data(), 4, w, h, layers}, view_f32{texels_f32.data(), 4, w, h, layers};
  const uint32_t size[2] = {w, h};
  const std::string base = std::string(kind) + " array " + std::to_string(w) + "x" + std::to_string(h) + "x" +
                           std::to_string(layers) + " linear clamp_to_edge";
  CaseRecorder model(base + (rgba8 ? " vs fixed8 model" : " vs fixed8 model (llvmpipe decode)"),
                     reference::FilterModel::Fixed8);
  CaseRecorder model_f32(base + (rgba8 ? " vs float32 model" : " vs float32 model (ideal decode)"),
                         reference::FilterModel::Float32);
  CaseRecorder bounds(base + " vs d3d11-minimum bounds", reference::FilterModel::Bounds);
  for (uint32_t i = 0; i < opt.samples; ++i) {
    const auto& in = pass.inputs[i];
    const uint32_t layer = uint32_t(in[2]);
    const auto describe = [&](bool f32) {
      return coord_text(in, 2) + ", layer " + std::to_string(layer) + ", " + taps_text(in, size, 2, f32);
    };
    model.add(got[i], reference::sample_bilinear(view, s[i], t[i], layer, Wrap::ClampToEdge),
              [&] { return describe(false); });
    model_f32.add(got[i], read_back(reference::sample_bilinear_f32(view_f32, s[i], t[i], layer)),
                  [&] { return describe(true); });
    if (rgba8)
      bounds.add(got[i],
                 reference::linear_filter_bounds(view, 2, s[i], t[i], 0, layer, Wrap::ClampToEdge).clamp(got[i]),
                 [&] { return describe(false); });
  }
  result.cases.push_back(model.finish());
  result.cases.push_back(model_f32.finish());
  if (rgba8) result.cases.push_back(bounds.finish());
}

}  // namespace

void probe_bilinear(GlContext& ctx, const ProbeOptions& opt, ProbeResult& r) {
  std::mt19937_64 rng(opt.seed);
  bilinear_case(r, 13, 7, GL_LINEAR, Wrap::ClampToEdge, opt, rng, true);
  bilinear_case(r, 16, 8, GL_LINEAR, Wrap::Repeat, opt, rng, false);
  bilinear_case(r, 13, 7, GL_LINEAR, Wrap::Repeat, opt, rng, false);
  bilinear_case(r, 13, 7, GL_NEAREST, Wrap::ClampToEdge, opt, rng, false);
  bilinear_case(r, 13, 7, GL_NEAREST, Wrap::Repeat, opt, rng, false);
  array_case(r, "rgba8", 129, 33, 3, opt, rng);
  if (ctx.info().has_extension("GL_EXT_texture_compression_s3tc")) {
    s3tc_bilinear_case(r, false, opt, rng);
    s3tc_bilinear_case(r, true, opt, rng);
    array_case(r, "dxt1", 132, 36, 2, opt, rng);
    array_case(r, "dxt3", 132, 36, 2, opt, rng);
  } else {
    r.notes.push_back("no GL_EXT_texture_compression_s3tc: the DXT1/DXT3 filtering cases were not run");
  }
  settle(r, {reference::FilterModel::Fixed8, reference::FilterModel::Float32});
}

void probe_trilinear(GlContext&, const ProbeOptions& opt, ProbeResult& r) {
  std::mt19937_64 rng(opt.seed + 1);
  const reference::DefectSet defects = reference::all_defects().measured_by("trilinear");
  struct Shape {
    uint32_t w, h, d;
    Wrap wrap;
    bool boundaries;  // half of the samples straddle the texel edges at multiples of 16, 32, 64 and 128
  };
  // Random texels at random coordinates; then shapes whose taps straddle every edge a driver might tile or
  // cache at, along x, y and z, and sizes that are not powers of two up to 256 (docs/probes.md).
  for (const Shape shape : {Shape{20, 17, 13, Wrap::ClampToEdge, false}, Shape{16, 8, 4, Wrap::Repeat, false},
                            Shape{20, 17, 13, Wrap::Repeat, false}, Shape{129, 9, 5, Wrap::ClampToEdge, true},
                            Shape{9, 129, 5, Wrap::ClampToEdge, true}, Shape{9, 5, 129, Wrap::ClampToEdge, true},
                            Shape{200, 33, 17, Wrap::ClampToEdge, true}, Shape{255, 17, 3, Wrap::ClampToEdge, true}}) {
    const uint32_t w = shape.w, h = shape.h, d = shape.d;
    const uint32_t size[3] = {w, h, d};
    const Wrap wrap = shape.wrap;
    const std::vector<uint8_t> voxels = random_bytes(size_t(w) * h * d, rng);
    Texture tex = create_texture(GL_TEXTURE_3D);
    texture_storage(tex.get(), GL_TEXTURE_3D, GL_R8, w, h, d);
    PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
    texture_image(tex.get(), GL_TEXTURE_3D, w, h, d, GL_RED, GL_UNSIGNED_BYTE, voxels.data());
    set_sampling(tex.get(), GL_TEXTURE_3D, GL_LINEAR, wrap);
    const uint32_t edge = shape.boundaries ? opt.samples / 2 : 0;
    std::vector<float> c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = probe_coordinates(size[a], opt.samples - edge, rng, -0.3f, 1.3f);
      const auto b = boundary_coordinates(size[a], edge, rng);
      c[a].insert(c[a].end(), b.begin(), b.end());
    }
    const auto &s = c[0], &t = c[1], &q = c[2];
    SamplePass pass;
    pass.declarations = "uniform sampler3D u_tex;\n";
    pass.body = "  o_color = textureLod(u_tex, in0.xyz, 0.0);";
    for (uint32_t i = 0; i < opt.samples; ++i) pass.inputs.push_back({s[i], t[i], q[i], 0});
    pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_3D); };
    const auto got = run_sample_pass(pass);
    const TextureView view{voxels.data(), 1, w, h, d};
    const std::string base =
        "r8 " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d) + " linear " + wrap_name(wrap);
    // softpipe's float32 model, and its defects, are known for CLAMP_TO_EDGE, the renderers' only case.
    const bool float_model = wrap == Wrap::ClampToEdge;
    const bool with_defects = float_model && !defects.empty();
    CaseRecorder model(base + " vs fixed8 model", reference::FilterModel::Fixed8);
    CaseRecorder model_f32(base + " vs float32 model", reference::FilterModel::Float32);
    CaseRecorder model_f32d(base + " vs float32 model" + with_defects_text(defects), reference::FilterModel::Float32, 4,
                            defects);
    CaseRecorder bounds(base + " vs d3d11-minimum bounds", reference::FilterModel::Bounds);
    for (uint32_t i = 0; i < opt.samples; ++i) {
      const auto& in = pass.inputs[i];
      const auto describe = [&](bool f32) {
        return coord_text(in, 3) + (wrap == Wrap::ClampToEdge ? ", " + taps_text(in, size, 3, f32) : "");
      };
      model.add(got[i], reference::sample_trilinear(view, s[i], t[i], q[i], wrap), [&] { return describe(false); });
      if (float_model)
        model_f32.add(got[i], read_back(reference::sample_trilinear_f32(view, s[i], t[i], q[i])),
                      [&] { return describe(true); });
      if (with_defects)
        model_f32d.add(got[i], read_back(reference::sample_trilinear_f32(view, s[i], t[i], q[i], defects)),
                       [&] { return describe(true); });
      bounds.add(got[i], reference::linear_filter_bounds(view, 3, s[i], t[i], q[i], 0, wrap).clamp(got[i]),
                 [&] { return describe(false); });
    }
    r.cases.push_back(model.finish());
    if (float_model) r.cases.push_back(model_f32.finish());
    if (with_defects) r.cases.push_back(model_f32d.finish());
    r.cases.push_back(bounds.finish());
  }
  settle(r, {reference::FilterModel::Fixed8, reference::FilterModel::Float32});
}

void probe_transfer(GlContext&, const ProbeOptions& opt, ProbeResult& r) {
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
  CaseRecorder model("rgba8 256 linear clamp_to_edge vs fixed8 model", reference::FilterModel::Fixed8);
  CaseRecorder model_f32("rgba8 256 linear clamp_to_edge vs float32 model", reference::FilterModel::Float32);
  for (size_t i = 0; i < s.size(); ++i) {
    const auto describe = [&] { return coord_text(pass.inputs[i], 1); };
    model.add(got[i], reference::transfer_lookup(table, s[i]), describe);
    model_f32.add(got[i], read_back(reference::transfer_lookup_f32(table.data(), int32_t(table.size()), s[i])),
                  describe);
  }
  r.cases.push_back(model.finish());
  r.cases.push_back(model_f32.finish());
  settle(r, {reference::FilterModel::Fixed8, reference::FilterModel::Float32});
}

}  // namespace pvtc::gpu
