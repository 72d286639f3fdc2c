#include "player/view_renderer.h"

#include <stdexcept>
#include <string>

#include "gpu/gl_error.h"
#include "util/error.h"

namespace pvtc::player {
namespace {

// The shaders follow gpu/slice_renderer.cpp operation for operation (docs/gpu.md): each slice is one
// full-viewport triangle, the fragment computes its volume coordinate from gl_FragCoord in unfused fp32.
const char* kVertexShader = R"(#version 450 core
flat out int v_slice;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
  v_slice = gl_InstanceID;
}
)";

const char* kFragmentHead = R"(#version 450 core
layout(std430, binding = 0) readonly buffer Slices { vec4 u_base[]; };
layout(binding = 1) uniform sampler1D u_transfer;
uniform vec3 u_du;
uniform vec3 u_dv;
uniform float u_inv255;
flat in int v_slice;
layout(location = 0) out vec4 o_color;

vec3 volume_coordinate() {
  precise vec3 x = gl_FragCoord.x * u_du;
  precise vec3 y = gl_FragCoord.y * u_dv;
  precise vec3 s = u_base[v_slice].xyz + x;
  precise vec3 v = s + y;
  return v;
}
)";

const char* kRawMain = R"(
layout(binding = 0) uniform sampler3D u_volume;
void main() {
  precise vec3 v = volume_coordinate();
  if (any(lessThan(v, vec3(0.0))) || any(greaterThan(v, vec3(1.0)))) discard;
  o_color = textureLod(u_transfer, textureLod(u_volume, v, 0.0).r, 0.0);
}
)";

// Fixed-point layer weights only (the player's scenes use LayerInterpolation::Fixed8).
const char* kArrayMain = R"(
layout(binding = 0) uniform sampler2DArray u_volume;
uniform vec2 u_xy_scale;
uniform float u_z_scale;
uniform int u_layers;
uniform float u_ccc_scale;
int to8(float x) { return int(round(x * 255.0)); }
void main() {
  precise vec3 v = volume_coordinate();
  if (any(lessThan(v, vec3(0.0))) || any(greaterThan(v, vec3(1.0)))) discard;
  precise vec2 st = v.xy * u_xy_scale;
  precise float zs = v.z * u_z_scale;
  int u = int(roundEven(zs)) - 128;
  int i0 = clamp(u >> 8, 0, u_layers - 1);
  int i1 = clamp((u >> 8) + 1, 0, u_layers - 1);
  int w = u & 255;
  vec4 a = textureLod(u_volume, vec3(st, float(i0)), 0.0);
  vec4 b = textureLod(u_volume, vec3(st, float(i1)), 0.0);
  int ca = to8(a[CHANNEL]), cb = to8(b[CHANNEL]);
  int c = ca + ((w * (cb - ca) + 128) >> 8);
#if EPVTC
  int aa = to8(a.a), ab = to8(b.a);
  int k = aa + ((w * (ab - aa) + 128) >> 8);
  precise float corr = float(k) * u_ccc_scale;
  precise float sum = float(c) + corr;
  precise float shifted = sum - 7.0;
  float value = shifted * u_inv255;
#else
  float value = float(c) * u_inv255;
#endif
  o_color = textureLod(u_transfer, value, 0.0);
}
)";

}  // namespace

ViewRenderer::ViewRenderer(gpu::GlContext& ctx, const reference::Scene& scene)
    : scene_(scene),
      transfer_(gpu::create_texture(GL_TEXTURE_1D)),
      slices_(gpu::create_buffer()),
      target_(scene.width, scene.height) {
  if (scene.framebuffer != reference::FramebufferFormat::RGBA8)
    throw UnsupportedError("the player renders into RGBA8 framebuffers only");
  if (scene.layers != reference::LayerInterpolation::Fixed8)
    throw UnsupportedError("the player interpolates PVTC layers with fixed-point weights only");
  PVTC_GL(glTextureStorage1D(transfer_.get(), 1, GL_RGBA8, GLsizei(reference::kTransferTableSize)));
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  PVTC_GL(glTextureSubImage1D(transfer_.get(), 0, 0, GLsizei(reference::kTransferTableSize), GL_RGBA,
                              GL_UNSIGNED_BYTE, scene.transfer.data()->data()));
  PVTC_GL(glTextureParameteri(transfer_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  PVTC_GL(glTextureParameteri(transfer_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR));
  PVTC_GL(glTextureParameteri(transfer_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE));
  PVTC_GL(glTextureParameteri(transfer_.get(), GL_TEXTURE_MAX_LEVEL, 0));
  const uint32_t n = reference::slice_geometry(scene_).slices.size();
  PVTC_GL(glNamedBufferStorage(slices_.get(), GLsizeiptr(n * 4 * sizeof(float)), nullptr, GL_DYNAMIC_STORAGE_BIT));
  GLuint vao = 0;
  PVTC_GL(glCreateVertexArrays(1, &vao));
  vao_ = gpu::VertexArray(vao);
  set_rotation(scene.rotation_deg);
}

void ViewRenderer::set_rotation(const std::array<double, 3>& rotation_deg) {
  scene_.rotation_deg = rotation_deg;
  geometry_ = reference::slice_geometry(scene_);
  std::vector<float> bases;
  bases.reserve(geometry_.slices.size() * 4);
  for (const auto& s : geometry_.slices) bases.insert(bases.end(), {s.base[0], s.base[1], s.base[2], 0.0f});
  PVTC_GL(glNamedBufferSubData(slices_.get(), 0, GLsizeiptr(bases.size() * sizeof(float)), bases.data()));
}

GLuint ViewRenderer::program_for(Format format, uint32_t channel) {
  gpu::Program& p = programs_[int(format)][format == Format::Raw ? 0 : channel];
  if (!p.get()) {
    std::string fs = kFragmentHead;
    if (format == Format::Raw) {
      fs += kRawMain;
    } else {
      fs.insert(fs.find('\n') + 1, "#define CHANNEL " + std::to_string(channel) + "\n#define EPVTC " +
                                       (format == Format::EPVTC ? "1" : "0") + "\n");
      fs += kArrayMain;
    }
    p = gpu::build_program(kVertexShader, fs);
  }
  return p.get();
}

void ViewRenderer::render(const gpu::GroupTexture& texture, uint32_t channel) {
  const Format f = texture.format();
  if (channel >= format_info(f).steps_per_group || texture.extent() != scene_.volume)
    throw std::invalid_argument("ViewRenderer::render: channel or texture does not fit the scene");
  const GLuint prog = program_for(f, channel);
  target_.bind();
  PVTC_GL(glViewport(0, 0, GLsizei(scene_.width), GLsizei(scene_.height)));
  PVTC_GL(glDisable(GL_DEPTH_TEST));
  PVTC_GL(glDisable(GL_DITHER));
  PVTC_GL(glClearColor(0, 0, 0, 0));
  PVTC_GL(glClear(GL_COLOR_BUFFER_BIT));
  PVTC_GL(glEnable(GL_BLEND));
  PVTC_GL(glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
  PVTC_GL(glUseProgram(prog));
  PVTC_GL(glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, slices_.get()));
  PVTC_GL(glBindTextureUnit(0, texture.id()));
  PVTC_GL(glBindTextureUnit(1, transfer_.get()));
  PVTC_GL(glUniform3f(glGetUniformLocation(prog, "u_du"), geometry_.du[0], geometry_.du[1], geometry_.du[2]));
  PVTC_GL(glUniform3f(glGetUniformLocation(prog, "u_dv"), geometry_.dv[0], geometry_.dv[1], geometry_.dv[2]));
  PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_inv255"), 1.0f / 255.0f));
  if (f != Format::Raw) {
    const Extent3 e = texture.extent(), p = texture.padded();
    PVTC_GL(glUniform2f(glGetUniformLocation(prog, "u_xy_scale"), float(double(e.x) / p.x), float(double(e.y) / p.y)));
    PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_z_scale"), float(e.z) * 256.0f));
    PVTC_GL(glUniform1i(glGetUniformLocation(prog, "u_layers"), GLint(e.z)));
    const float ccc = scene_.ccc == CccFormula::Exact ? float(15.0 / 255.0) : 1.0f / 16.0f;
    if (f == Format::EPVTC) PVTC_GL(glUniform1f(glGetUniformLocation(prog, "u_ccc_scale"), ccc));
  }
  PVTC_GL(glBindVertexArray(vao_.get()));
  PVTC_GL(glDrawArraysInstanced(GL_TRIANGLES, 0, 3, GLsizei(geometry_.slices.size())));
  PVTC_GL(glBindVertexArray(0));
  PVTC_GL(glUseProgram(0));
  PVTC_GL(glDisable(GL_BLEND));
}

}  // namespace pvtc::player
