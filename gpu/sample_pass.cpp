#include "gpu/sample_pass.h"

#include <algorithm>

#include "gpu/gl_error.h"
#include "gpu/gl_features.h"
#include "gpu/gl_objects.h"

namespace pvtc::gpu {
namespace {

constexpr uint32_t kRowLength = 256;
constexpr uint32_t kInputUnit = 7;  // the inputs' buffer texture; probes bind theirs from unit 0

const char* kVertexShader = R"(
// One triangle covering the viewport; no vertex data.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

}  // namespace

namespace {

// Inputs per draw: larger passes are drawn in parts. A buffer texture holds at least 65536 texels (GL 3.3's
// minimum); softpipe reports 65536 but returns wrong texels for indices past 32767 (measured: exactly the
// upper half of a 65536-input part differed), so parts stay well below both. The target is kRowLength
// wide, so the fragment's pixel index is its input's index within the part.
constexpr uint32_t kInputsPerDraw = 16384;
uint32_t inputs_per_draw() {
  GLint max = 0;
  PVTC_GL(glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max));
  return std::max<uint32_t>(kRowLength, std::min<uint32_t>(uint32_t(std::max(max, 0)), kInputsPerDraw));
}

void draw_part(const SamplePass& pass, const Program& program, uint32_t first, uint32_t count,
               std::vector<reference::Texel>& out) {
  const uint32_t width = std::min(count, kRowLength);
  const uint32_t height = (count + width - 1) / width;
  std::vector<std::array<float, 4>> padded(size_t(width) * height, {0, 0, 0, 0});
  std::copy(pass.inputs.begin() + first, pass.inputs.begin() + first + count, padded.begin());
  Buffer input_buffer = create_buffer();
  buffer_storage(input_buffer.get(), padded.size() * sizeof(padded[0]), padded.data(), false);
  const Texture inputs = buffer_texture_rgba32f(input_buffer);

  RenderTarget target(width, height);
  if (pass.destination) {
    std::vector<uint8_t> dst(size_t(width) * height * 4, 0);
    for (uint32_t i = 0; i < count; ++i)
      std::copy((*pass.destination)[first + i].begin(), (*pass.destination)[first + i].end(), dst.begin() + 4 * i);
    target.upload(dst);
    PVTC_GL(glEnable(GL_BLEND));
    PVTC_GL(glBlendFunc(pass.src_factor, pass.dst_factor));
  } else {
    PVTC_GL(glDisable(GL_BLEND));
  }
  PVTC_GL(glDisable(GL_DEPTH_TEST));
  PVTC_GL(glDisable(GL_DITHER));  // dithering would perturb the RGBA8 output conversion

  const VertexArray vao = create_vertex_array();
  PVTC_GL(glBindVertexArray(vao.get()));
  PVTC_GL(glUseProgram(program.get()));
  bind_texture_unit(kInputUnit, inputs.get(), GL_TEXTURE_BUFFER);
  bind_sampler_uniform(program.get(), "u_inputs", GLint(kInputUnit));
  bind_sampler_uniform(program.get(), "u_tex", 0);
  if (pass.bind) pass.bind(program.get());
  PVTC_GL(glDrawArrays(GL_TRIANGLES, 0, 3));
  PVTC_GL(glDisable(GL_BLEND));
  PVTC_GL(glUseProgram(0));
  PVTC_GL(glBindVertexArray(0));

  const std::vector<uint8_t> rgba = target.read_rgba8();
  for (uint32_t i = 0; i < count; ++i)
    std::copy(rgba.begin() + 4 * i, rgba.begin() + 4 * i + 4, out[first + i].begin());
}

}  // namespace

std::vector<reference::Texel> run_sample_pass(const SamplePass& pass) {
  const uint32_t count = uint32_t(pass.inputs.size());
  if (count == 0) return {};
  if (pass.destination && pass.destination->size() != count)
    throw GlError("run_sample_pass: one destination texel per input needed");
  const std::string prologue = current_features().glsl_prologue();
  const std::string fragment = prologue +
                               "uniform samplerBuffer u_inputs;\n"
                               "layout(location = 0) out vec4 o_color;\n" +
                               pass.declarations +
                               "\nvoid main() {\n"
                               "  ivec2 xy = ivec2(gl_FragCoord.xy);\n"
                               "  int pixel = xy.y * " +
                               std::to_string(std::min(count, kRowLength)) +
                               " + xy.x;\n"
                               "  vec4 in0 = texelFetch(u_inputs, pixel);\n" +
                               pass.body + "\n}\n";
  const Program program = build_program(prologue + kVertexShader, fragment);
  std::vector<reference::Texel> out(count);
  const uint32_t part = inputs_per_draw();
  for (uint32_t first = 0; first < count; first += part)
    draw_part(pass, program, first, std::min(part, count - first), out);
  return out;
}

}  // namespace pvtc::gpu
