// pvtc gpuinfo: what the headless GL path finds: EGL platform and devices, the GL renderer and version,
// and the extensions the project cares about.
#include <cstdio>
#include <cstdlib>

#include "cli/exit_status.h"
#include "cli/gl/module.h"
#include "cli/gl_options.h"
#include "codec/format.h"
#include "gpu/context.h"
#include "gpu/volume_texture.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

constexpr const char* kRelevant[] = {
    "GL_EXT_texture_compression_s3tc",      // DXT1/DXT3 upload (PVTC, E-PVTC)
    "GL_NV_texture_compression_vtc",        // S3TC on GL_TEXTURE_3D in the VTC brick layout (SPEC §4)
    "GL_KHR_texture_compression_astc_ldr",  // ASTC 2D footprints (the astc formats' 2D arrays)
    "GL_OES_texture_compression_astc",      // ASTC 3D footprints
    "GL_KHR_debug",                         // GL errors as exceptions naming the call
    "GL_ARB_direct_state_access",
    "GL_ARB_texture_storage",
    "GL_ARB_buffer_storage",
    "GL_ARB_gpu_shader5",  // precise on a 3.3 context
    "GL_ARB_timer_query",
};

void print_context(const gpu::GlInfo& info) {
  std::printf("platform:    %s (EGL %s, %s)\n", info.platform.c_str(), info.egl_version.c_str(),
              info.egl_vendor.c_str());
  std::printf("vendor:      %s\n", info.vendor.c_str());
  std::printf("renderer:    %s\n", info.renderer.c_str());
  std::printf("version:     %s\n", info.version.c_str());
  std::printf("GLSL:        %s\n", info.glsl_version.c_str());
  std::printf("GL path:     OpenGL %d.%d core, shaders in GLSL %d, optional features:\n", info.features.version / 10,
              info.features.version % 10, info.features.glsl_version);
  for (const auto& [name, used] : info.features.list())
    std::printf("  %-34s %s\n", std::string(name).c_str(), used ? "used" : "not offered");
  std::printf("extensions:  %zu, of which:\n", info.extensions.size());
  for (const char* e : kRelevant) std::printf("  %-34s %s\n", e, info.has_extension(e) ? "yes" : "no");
  // Which of the project's formats the GL path takes here: runs of kFormats that need the same extension.
  std::printf("formats:     the GL path takes\n");
  for (size_t i = 0; i < std::size(kFormats);) {
    const std::string_view ext = gpu::gl_format_info(kFormats[i].format).extension;
    size_t j = i + 1;
    while (j < std::size(kFormats) && gpu::gl_format_info(kFormats[j].format).extension == ext) ++j;
    const std::string run = j - i == 1 ? std::string(kFormats[i].name)
                                       : std::string(kFormats[i].name) + " .. " + std::string(kFormats[j - 1].name) +
                                             " (" + std::to_string(j - i) + ")";
    const std::string why = gpu::format_unsupported(info, kFormats[i].format);
    std::printf("  %-40s %s\n", run.c_str(), why.empty() ? "yes" : ("no: " + why).c_str());
    i = j;
  }
  if (info.is_llvmpipe()) {
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("llvmpipe:    LP_NUM_THREADS=%s (rasteriser threads; default: one per CPU)\n",
                threads ? threads : "unset");
  }
}

}  // namespace

int gl::gpuinfo(const GpuinfoArgs& a) {
  if (a.list) {
    const auto devices = gpu::list_egl_devices();
    std::printf("%zu EGL device(s):\n", devices.size());
    for (const auto& d : devices) {
      std::string renderer;
      try {
        gpu::ContextOptions opt;
        opt.device = d.index;
        opt.debug = false;
        gpu::GlContext ctx(opt);
        renderer = ctx.info().renderer + ", OpenGL " + ctx.info().version;
      } catch (const std::exception& e) {
        renderer = std::string("no usable OpenGL context: ") + e.what();
      }
      std::printf("  %d: %s%s%s\n      %s\n", d.index, d.software ? "software (Mesa)" : "hardware",
                  d.drm_device.empty() ? "" : ", ", d.drm_device.c_str(), renderer.c_str());
    }
    return int(kOk);
  }
  gpu::GlContext ctx(context_options(a.gl));
  print_context(ctx.info());
  if (a.all_extensions)
    for (const auto& e : ctx.info().extensions) std::printf("  %s\n", e.c_str());
  return int(kOk);
}

}  // namespace pvtc::cli
