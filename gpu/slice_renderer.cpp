#include "gpu/slice_renderer.h"

#include <string>

#include "codec/ccc.h"
#include "gpu/gl_error.h"
#include "gpu/gl_features.h"
#include "util/error.h"

namespace pvtc::gpu {

using reference::kReadoutValues;
namespace {

const char* kVertexShader = R"(
// One triangle covering the viewport per instance (= slice); the slice index reaches the fragment flat.
flat out int v_slice;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
  v_slice = gl_InstanceID;
}
)";

// The common part: the volume coordinate from gl_FragCoord (unfused, in the order of
// reference::volume_coordinate), the inside test, the transfer-function lookup.
//
// With READOUT defined the same code runs for one pixel u_pixel of every slice at once (fragment x = the
// slice) and writes, instead of a colour, the intermediate value u_readout names (ReadoutValue, as four
// bytes of its bits), so a differing frame can be attributed stage by stage (readout()). PVTC_READ(k, x)
// marks where each value is final; it is empty in the renderer's own programs.
const char* kFragmentHead = R"(
uniform samplerBuffer u_slices;   // RGBA32F: slice k's base point in xyz (exact floats)
uniform sampler1D u_transfer;
uniform vec3 u_du;
uniform vec3 u_dv;
uniform float u_inv255;   // fp32(1/255): an 8-bit value k as the filter returns it, k * fp32(1/255)
flat in int v_slice;
layout(location = 0) out vec4 o_color;

#if READOUT
uniform int u_readout;
uniform vec2 u_pixel;
#define SLICE int(gl_FragCoord.x)
#define FRAG_XY u_pixel
// Bytes as (k + 0.25) / 255, which a conversion to 8 bits returns as k whether it rounds or truncates.
void emit(uint bits) {
  o_color = (vec4(uvec4(bits & 255u, (bits >> 8) & 255u, (bits >> 16) & 255u, bits >> 24)) + 0.25) / 255.0;
}
#define PVTC_READ(k, bits) if (u_readout == k) { emit(bits); return; }
#else
#define SLICE v_slice
#define FRAG_XY gl_FragCoord.xy
#define PVTC_READ(k, bits)
#endif
#define F2U(x) floatBitsToUint(x)

vec3 volume_coordinate() {
  precise vec3 x = FRAG_XY.x * u_du;
  precise vec3 y = FRAG_XY.y * u_dv;
  precise vec3 s = texelFetch(u_slices, SLICE).xyz + x;
  precise vec3 v = s + y;
  return v;
}

bool outside(vec3 v) { return any(lessThan(v, vec3(0.0))) || any(greaterThan(v, vec3(1.0))); }
// v's readouts come before the inside test (a discarded fragment leaves the readout's clear value).
#define PVTC_READ_V(v) PVTC_READ(0, F2U(v.x)) PVTC_READ(1, F2U(v.y)) PVTC_READ(2, F2U(v.z))

void shade(float value) {   // value: an 8-bit value as k * fp32(1/255) (or the float layer variant)
  PVTC_READ(9, F2U(value))
  o_color = textureLod(u_transfer, value, 0.0);
}
)";

// Raw groups: hardware trilinear on the R8 3D texture.
const char* kRawMain = R"(
uniform sampler3D u_volume;
void main() {
  precise vec3 v = volume_coordinate();
  PVTC_READ_V(v)
  if (outside(v)) discard;
  vec3 tc = v;
  PVTC_READ(3, 1u) PVTC_READ(4, F2U(tc.x)) PVTC_READ(5, F2U(tc.y)) PVTC_READ(6, F2U(tc.z))
  shade(textureLod(u_volume, tc, 0.0).r);
}
)";

// PVTC / E-PVTC groups: bilinear within a layer (hardware), between layers the 8-bit fixed-point weight of
// hardware trilinear, in integers (SPEC §6, §7). CHANNEL selects the step (one program per channel).
const char* kArrayMain = R"(
uniform sampler2DArray u_volume;
uniform vec2 u_xy_scale;    // true / padded size along x and y
uniform float u_z_scale;    // fp32(Z * 256)
uniform int u_layers;       // Z
uniform int u_fixed_layers; // 1: fixed-point layer weights; 0: float mix
uniform float u_ccc_scale;  // E-PVTC: fp32(15/255) (exact formula) or 1/16 (thesis), per 8-bit alpha unit
uniform float u_ccc_bias;   // E-PVTC float layers: fp32(7/255)

int to8(float x) { return int(round(x * 255.0)); }   // exact: x = k * fp32(1/255)

void main() {
  precise vec3 v = volume_coordinate();
  PVTC_READ_V(v)
  if (outside(v)) discard;
  precise vec2 st = v.xy * u_xy_scale;
  precise float zs = v.z * u_z_scale;
  PVTC_READ(3, 1u) PVTC_READ(4, F2U(st.x)) PVTC_READ(5, F2U(st.y)) PVTC_READ(6, F2U(zs))
  int u = int(roundEven(zs)) - 128;
  int i0 = clamp(u >> 8, 0, u_layers - 1);
  int i1 = clamp((u >> 8) + 1, 0, u_layers - 1);
  int w = u & 255;
  PVTC_READ(7, uint(i0) | (uint(i1) << 11) | (uint(w) << 22))
  vec4 a = textureLod(u_volume, vec3(st, float(i0)), 0.0);
  vec4 b = textureLod(u_volume, vec3(st, float(i1)), 0.0);
  PVTC_READ(8, uint(to8(a[CHANNEL])) | (uint(to8(b[CHANNEL])) << 8) | (uint(to8(a.a)) << 16) | (uint(to8(b.a)) << 24))
  float value;
  if (u_fixed_layers == 1) {
    int ca = to8(a[CHANNEL]), cb = to8(b[CHANNEL]);
    int c = ca + ((w * (cb - ca) + 128) >> 8);
    PVTC_READ(10, uint(c))
#if EPVTC
    int aa = to8(a.a), ab = to8(b.a);
    int k = aa + ((w * (ab - aa) + 128) >> 8);
    precise float corr = float(k) * u_ccc_scale;   // codec/ccc.h ccc_correct_fixed8, in its order
    precise float sum = float(c) + corr;
    precise float shifted = sum - CCC_BIAS8;
    value = shifted * u_inv255;
#else
    value = float(c) * u_inv255;
#endif
  } else {
    // a + w·(b − a) in fp32, each operation rounded, never fused; E-PVTC then corrects after filtering
    // with codec/ccc.h's float form (v + a·scale) − fp32(7/255).
    float wf = float(w) * (1.0 / 256.0);   // exact
    precise float d = b[CHANNEL] - a[CHANNEL];
    precise float m = wf * d;
    precise float c = a[CHANNEL] + m;
    PVTC_READ(10, F2U(c))
#if EPVTC
    precise float e = b.a - a.a;
    precise float n = wf * e;
    precise float k = a.a + n;
    precise float corrected = c + k * u_ccc_scale;
    precise float shifted = corrected - u_ccc_bias;
    value = shifted;
#else
    value = c;
#endif
  }
  shade(value);
}
)";

// PVTC / E-PVTC groups as VTC 3D textures (NV_texture_compression_vtc): the hardware filters all three
// directions, so the layer-interpolation mode does not apply and E-PVTC corrects after filtering with
// codec/ccc.h's float form. The reference renderer does not model this path (docs/gpu.md).
const char* kVtcMain = R"(
uniform sampler3D u_volume;
uniform vec2 u_xy_scale;    // true / padded size along x and y
uniform float u_ccc_scale;  // E-PVTC: fp32(15/255) (exact formula) or 1/16 (thesis), per unit of alpha
uniform float u_ccc_bias;   // E-PVTC: fp32(7/255)
void main() {
  precise vec3 v = volume_coordinate();
  PVTC_READ_V(v)
  if (outside(v)) discard;
  precise vec2 st = v.xy * u_xy_scale;
  vec4 t = textureLod(u_volume, vec3(st, v.z), 0.0);
#if EPVTC
  precise float corrected = t[CHANNEL] + t.a * u_ccc_scale;
  precise float shifted = corrected - u_ccc_bias;
  shade(shifted);
#else
  shade(t[CHANNEL]);
#endif
}
)";

}  // namespace

SliceRenderer::SliceRenderer(GlContext& ctx, const reference::Scene& scene)
    : ctx_(ctx),
      scene_(scene),
      geometry_(reference::slice_geometry(scene)),
      transfer_(create_texture(GL_TEXTURE_1D)),
      slices_(create_buffer()),
      target_(scene.width, scene.height),
      vao_(create_vertex_array()) {
  if (scene.framebuffer != reference::FramebufferFormat::RGBA8)
    throw UnsupportedError("the GL slice renderer writes RGBA8 framebuffers only (asked for " +
                           std::string(reference::to_string(scene.framebuffer)) + ")");
  const GLuint tf = transfer_.get();
  texture_storage(tf, GL_TEXTURE_1D, GL_RGBA8, reference::kTransferTableSize);
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  texture_image(tf, GL_TEXTURE_1D, reference::kTransferTableSize, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                scene.transfer.data()->data());
  texture_parameter(tf, GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  texture_parameter(tf, GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  texture_parameter(tf, GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  texture_parameter(tf, GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);
  // The slice count does not depend on the view, so one allocation serves every set_rotation().
  buffer_storage(slices_.get(), geometry_.slices.size() * 4 * sizeof(float), nullptr, true);
  slice_texture_ = buffer_texture_rgba32f(slices_);
  upload_slices();
}

void SliceRenderer::upload_slices() {
  std::vector<float> bases;
  bases.reserve(geometry_.slices.size() * 4);
  for (const auto& s : geometry_.slices) bases.insert(bases.end(), {s.base[0], s.base[1], s.base[2], 0.0f});
  buffer_sub_data(slices_.get(), 0, bases.size() * sizeof(float), bases.data());
}

void SliceRenderer::set_rotation(const std::array<double, 3>& rotation_deg) {
  scene_.rotation_deg = rotation_deg;
  geometry_ = reference::slice_geometry(scene_);
  upload_slices();
}

const Program& SliceRenderer::program_for(Format format, Layout layout, uint32_t channel, bool readout) {
  const bool vtc = layout == Layout::VtcBricks;
  const int kind = format == Format::Raw ? 0 : format == Format::EPVTC ? 2 : 1;
  Program& p = programs_[readout][vtc][kind][format == Format::Raw ? 0 : channel];
  if (!p.get()) {
    const std::string prologue = current_features().glsl_prologue();
    std::string fs = prologue + kFragmentHead;
    std::string defines = std::string("#define READOUT ") + (readout ? "1" : "0") + "\n";
    if (format == Format::Raw) {
      fs += kRawMain;
    } else {
      // The CCC's 8-bit bias comes from codec/ccc.h, the one definition of the formulas.
      defines += "#define CHANNEL " + std::to_string(channel) + "\n#define EPVTC " +
                 (format == Format::EPVTC ? "1" : "0") + "\n#define CCC_BIAS8 " + std::to_string(kCccBias8) + ".0\n";
      fs += vtc ? kVtcMain : kArrayMain;
    }
    fs.insert(prologue.size(), defines);
    p = build_program(prologue + kVertexShader, fs);
  }
  return p;
}

std::vector<uint8_t> SliceRenderer::render(const GroupTexture& texture, uint32_t channel) {
  draw(texture, channel);
  return read_rgba8();
}

void SliceRenderer::draw(const GroupTexture& texture, uint32_t channel) {
  use_program(texture, channel, false);  // bound, its uniforms set: the program itself is not needed here
  target_.bind();
  PVTC_GL(glDisable(GL_DEPTH_TEST));
  PVTC_GL(glDisable(GL_DITHER));
  PVTC_GL(glClearColor(0, 0, 0, 0));
  PVTC_GL(glClear(GL_COLOR_BUFFER_BIT));
  PVTC_GL(glEnable(GL_BLEND));
  PVTC_GL(glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
  PVTC_GL(glBindVertexArray(vao_.get()));
  PVTC_GL(glDrawArraysInstanced(GL_TRIANGLES, 0, 3, GLsizei(geometry_.slices.size())));
  PVTC_GL(glBindVertexArray(0));
  PVTC_GL(glUseProgram(0));
  PVTC_GL(glDisable(GL_BLEND));
}

std::vector<SliceReadout> SliceRenderer::readout(const GroupTexture& texture, uint32_t channel, uint32_t px,
                                                 uint32_t py) {
  if (px >= scene_.width || py >= scene_.height)
    throw std::invalid_argument("SliceRenderer::readout: pixel (" + std::to_string(px) + ", " + std::to_string(py) +
                                ") outside the " + std::to_string(scene_.width) + "x" + std::to_string(scene_.height) +
                                " viewport");
  const uint32_t n = uint32_t(geometry_.slices.size());
  const GLuint prog = use_program(texture, channel, true);
  // The pixel's centre, as gl_FragCoord has it.
  PVTC_GL(glUniform2f(glGetUniformLocation(prog, "u_pixel"), float(px) + 0.5f, float(py) + 0.5f));
  RenderTarget strip(n, 1);
  strip.bind();
  PVTC_GL(glDisable(GL_DEPTH_TEST));
  PVTC_GL(glDisable(GL_DITHER));
  PVTC_GL(glDisable(GL_BLEND));
  PVTC_GL(glClearColor(1, 1, 1, 1));  // all bits set: "no fragment" (no readout is a NaN)
  PVTC_GL(glBindVertexArray(vao_.get()));
  std::vector<SliceReadout> out(n);
  for (int k = 0; k < kReadoutValues + 1; ++k) {
    PVTC_GL(glClear(GL_COLOR_BUFFER_BIT));
    PVTC_GL(glUniform1i(glGetUniformLocation(prog, "u_readout"), k));
    PVTC_GL(glDrawArrays(GL_TRIANGLES, 0, 3));
    const std::vector<uint8_t> rgba = strip.read_rgba8();
    for (uint32_t i = 0; i < n; ++i) {
      const uint8_t* b = rgba.data() + 4 * i;
      if (k == kReadoutValues)
        std::copy(b, b + 4, out[i].tf.begin());
      else
        out[i].bits[k] = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
    }
  }
  PVTC_GL(glBindVertexArray(0));
  PVTC_GL(glUseProgram(0));
  return out;
}

GLuint SliceRenderer::use_program(const GroupTexture& texture, uint32_t channel, bool readout) {
  const Format f = texture.format();
  if (channel >= format_info(f).steps_per_group)
    throw std::invalid_argument("SliceRenderer::render: channel " + std::to_string(channel) + " of a " +
                                std::string(to_string(f)) + " group");
  if (texture.extent() != scene_.volume)
    throw std::invalid_argument("SliceRenderer::render: the texture is " + texture.extent().to_string() +
                                ", the scene's volume " + scene_.volume.to_string());
  const GLuint prog = program_for(f, texture.layout(), channel, readout).get();
  PVTC_GL(glUseProgram(prog));
  bind_texture_unit(0, texture.id(), texture.target());
  bind_texture_unit(1, transfer_.get(), GL_TEXTURE_1D);
  bind_texture_unit(2, slice_texture_.get(), GL_TEXTURE_BUFFER);
  bind_sampler_uniform(prog, "u_volume", 0);
  bind_sampler_uniform(prog, "u_transfer", 1);
  bind_sampler_uniform(prog, "u_slices", 2);
  PVTC_GL(glUniform3f(glGetUniformLocation(prog, "u_du"), geometry_.du[0], geometry_.du[1], geometry_.du[2]));
  PVTC_GL(glUniform3f(glGetUniformLocation(prog, "u_dv"), geometry_.dv[0], geometry_.dv[1], geometry_.dv[2]));
  PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_inv255"), 1.0f / 255.0f));
  if (f != Format::Raw) {
    const Extent3 e = texture.extent(), p = texture.padded();
    PVTC_GL(glUniform2f(glGetUniformLocation(prog, "u_xy_scale"), float(double(e.x) / p.x), float(double(e.y) / p.y)));
    if (texture.layout() != Layout::VtcBricks) {
      PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_z_scale"), float(e.z) * 256.0f));
      PVTC_GL(glUniform1i(glGetUniformLocation(prog, "u_layers"), GLint(e.z)));
      PVTC_GL(glUniform1i(glGetUniformLocation(prog, "u_fixed_layers"),
                          scene_.layers == reference::LayerInterpolation::Fixed8 ? 1 : 0));
    }
    if (f == Format::EPVTC) {
      const CccFloatConstants ccc = ccc_float_constants(scene_.ccc);
      PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_ccc_scale"), ccc.scale));
      PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_ccc_bias"), ccc.bias));
    }
  }
  return prog;
}

}  // namespace pvtc::gpu
