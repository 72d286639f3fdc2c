#include "gpu/gl_features.h"

#include <algorithm>
#include <cstdlib>

#include "util/error.h"

namespace pvtc::gpu {
namespace {

thread_local const GlFeatures* t_current = nullptr;

bool has(const std::vector<std::string>& extensions, std::string_view name) {
  return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
}

}  // namespace

GlFeatures detect_features(int version, const std::vector<std::string>& extensions, bool baseline) {
  GlFeatures f;
  f.version = version;
  f.glsl_version = version >= 45 ? 450 : 330;
  if (baseline) return f;
  f.direct_state_access = version >= 45 || has(extensions, "GL_ARB_direct_state_access");
  f.immutable_storage = version >= 42 || has(extensions, "GL_ARB_texture_storage");
  f.buffer_storage = version >= 44 || has(extensions, "GL_ARB_buffer_storage");
  f.precise = version >= 40 || has(extensions, "GL_ARB_gpu_shader5");
  f.debug_output = version >= 43 || has(extensions, "GL_KHR_debug");
  return f;
}

bool baseline_requested() {
  const char* v = std::getenv("PVTC_GL_FEATURES");
  if (!v || !*v || std::string_view(v) == "all") return false;
  if (std::string_view(v) == "baseline") return true;
  throw UsageError(std::string("PVTC_GL_FEATURES is '") + v + "': it takes 'baseline' or 'all'");
}

std::string GlFeatures::glsl_prologue() const {
  if (glsl_version >= 450) return "#version 450 core\n";
  std::string s = "#version 330 core\n";
  // GLSL 3.30 has no `precise`: ARB_gpu_shader5 brings it; without it the qualifier means nothing.
  s += precise ? "#extension GL_ARB_gpu_shader5 : require\n" : "#define precise\n";
  return s;
}

std::vector<std::pair<std::string_view, bool>> GlFeatures::list() const {
  return {{"direct state access", direct_state_access},
          {"immutable texture storage", immutable_storage},
          {"immutable buffer storage", buffer_storage},
          {"precise (GLSL 4.00 / ARB_gpu_shader5)", precise},
          {"debug output (KHR_debug)", debug_output}};
}

const GlFeatures& current_features() {
  if (!t_current) throw std::logic_error("gpu: a GL call without a current GlContext on this thread");
  return *t_current;
}

const GlFeatures* current_features_if_any() { return t_current; }

void set_current_features(const GlFeatures* features) { t_current = features; }

}  // namespace pvtc::gpu
