// What the OpenGL path uses beyond its baseline, OpenGL 3.3 core + EXT_texture_compression_s3tc, decided
// once per context (GlContext fills it when the context is made) and read by every GL call site of gpu/
// through current_features(): one code path whose few optional calls switch on these flags, never two
// copies of the renderer. Each feature is used only where the context offers it:
//   direct state access    GL 4.5 or ARB_direct_state_access   (else bind-to-edit on texture unit 0)
//   immutable storage      GL 4.2 or ARB_texture_storage       (else glTexImage* with no data)
//   buffer storage         GL 4.4 or ARB_buffer_storage        (else glBufferData)
//   precise                GLSL 4.00 or ARB_gpu_shader5        (else the qualifier is defined away: the
//                                                                 probes then say whether the driver fuses)
//   debug output           GL 4.3 or KHR_debug                  (else errors are named by glGetError only)
// PVTC_GL_FEATURES=baseline in the environment turns every optional feature off (tests run the baseline
// path on a 4.5 driver with it and must get the same bytes).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pvtc::gpu {

struct GlFeatures {
  int version = 0;       // the context's OpenGL version, major · 10 + minor (33, 45, ...)
  int glsl_version = 0;  // the GLSL version the shaders are written against: 330 or 450
  bool direct_state_access = false;
  bool immutable_storage = false;
  bool buffer_storage = false;
  bool precise = false;
  bool debug_output = false;

  // "#version ...", and where needed the extension or the define that makes `precise` compile.
  std::string glsl_prologue() const;
  // Name and whether it is used, for `pvtc gpuinfo`.
  std::vector<std::pair<std::string_view, bool>> list() const;
};

// The features of a context with this version and these extensions; `baseline` turns all optional ones off.
GlFeatures detect_features(int version, const std::vector<std::string>& extensions, bool baseline);
// Whether PVTC_GL_FEATURES=baseline is set (anything else there is a UsageError naming the variable).
bool baseline_requested();

// The features of the context current on this thread (GlContext sets them when it makes a context current).
const GlFeatures& current_features();
const GlFeatures* current_features_if_any();
void set_current_features(const GlFeatures* features);

}  // namespace pvtc::gpu
