#include "gpu/sample_pass.h"

#include <algorithm>

#include "gpu/gl_error.h"
#include "gpu/gl_objects.h"

namespace pvtc::gpu {
namespace {

constexpr uint32_t kRowLength = 256;

const char* kVertexShader = R"(#version 450 core
// One triangle covering the viewport; no vertex data.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

}  // namespace

std::vector<reference::Texel> run_sample_pass(const SamplePass& pass) {
  const uint32_t count = uint32_t(pass.inputs.size());
  if (count == 0) return {};
  const uint32_t width = std::min(count, kRowLength);
  const uint32_t height = (count + width - 1) / width;

  const std::string fragment = std::string("#version 450 core\n") +
                               "layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };\n"
                               "layout(location = 0) out vec4 o_color;\n" +
                               pass.declarations +
                               "\nvoid main() {\n"
                               "  ivec2 xy = ivec2(gl_FragCoord.xy);\n"
                               "  int pixel = xy.y * " + std::to_string(width) + " + xy.x;\n"
                               "  vec4 in0 = inputs[pixel];\n" +
                               pass.body + "\n}\n";
  Program program = build_program(kVertexShader, fragment);

  std::vector<std::array<float, 4>> padded(size_t(width) * height, {0, 0, 0, 0});
  std::copy(pass.inputs.begin(), pass.inputs.end(), padded.begin());
  Buffer ssbo = create_buffer();
  PVTC_GL(glNamedBufferStorage(ssbo.get(), GLsizeiptr(padded.size() * sizeof(padded[0])), padded.data(), 0));
  PVTC_GL(glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ssbo.get()));

  RenderTarget target(width, height);
  if (pass.destination) {
    if (pass.destination->size() != count) throw GlError("run_sample_pass: one destination texel per input needed");
    std::vector<uint8_t> dst(size_t(width) * height * 4, 0);
    for (uint32_t i = 0; i < count; ++i)
      std::copy((*pass.destination)[i].begin(), (*pass.destination)[i].end(), dst.begin() + 4 * i);
    target.upload(dst);
    PVTC_GL(glEnable(GL_BLEND));
    PVTC_GL(glBlendFunc(pass.src_factor, pass.dst_factor));
  } else {
    PVTC_GL(glDisable(GL_BLEND));
  }
  PVTC_GL(glDisable(GL_DEPTH_TEST));
  PVTC_GL(glDisable(GL_DITHER));  // dithering would perturb the RGBA8 output conversion

  GLuint vao_id = 0;
  PVTC_GL(glCreateVertexArrays(1, &vao_id));
  VertexArray vao(vao_id);
  PVTC_GL(glBindVertexArray(vao.get()));
  PVTC_GL(glUseProgram(program.get()));
  if (pass.bind) pass.bind(program.get());
  PVTC_GL(glDrawArrays(GL_TRIANGLES, 0, 3));
  PVTC_GL(glDisable(GL_BLEND));
  PVTC_GL(glUseProgram(0));
  PVTC_GL(glBindVertexArray(0));

  const std::vector<uint8_t> rgba = target.read_rgba8();
  std::vector<reference::Texel> out(count);
  for (uint32_t i = 0; i < count; ++i) std::copy(rgba.begin() + 4 * i, rgba.begin() + 4 * i + 4, out[i].begin());
  return out;
}

}  // namespace pvtc::gpu
