// The probes' one way of asking the driver a question: draw one full-screen triangle into an RGBA8
// target where pixel p evaluates a fragment shader on the p-th input vec4 (texelFetch from an RGBA32F buffer
// texture, so its float bits are exact and no varying interpolation is involved) and writes one RGBA8 result.
// A sampler uniform named u_tex is bound to texture unit 0.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gpu/gl.h"
#include "reference/texel.h"

namespace pvtc::gpu {

struct SamplePass {
  // GLSL declared before main() (samplers, uniforms, helpers).
  std::string declarations;
  // GLSL statements in main(); `in0` is this pixel's input (vec4), `pixel` its index (int); they assign
  // `o_color` (vec4).
  std::string body;
  std::vector<std::array<float, 4>> inputs;  // one per sample
  // Binds textures (bind_texture_unit) and sets uniforms after the program is in use (program id given).
  std::function<void(GLuint program)> bind;
  // Blending: the target first holds `destination` (one RGBA8 texel per sample), then the pass draws
  // with glBlendFunc(src_factor, dst_factor).
  std::optional<std::vector<reference::Texel>> destination;
  GLenum src_factor = GL_ONE, dst_factor = GL_ZERO;
};

// One RGBA8 result per input, in input order.
std::vector<reference::Texel> run_sample_pass(const SamplePass& pass);

}  // namespace pvtc::gpu
