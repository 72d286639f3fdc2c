// A headless OpenGL core context through EGL, rendering into framebuffer objects only (SPEC §6): 4.5 where
// the driver offers it, else 3.3 (softpipe, 3.3-class hardware); what the path then uses beyond 3.3 is
// decided once, here (gpu/gl_features.h). Platforms: Mesa's surfaceless platform (the default; llvmpipe
// where there is no GPU, which is every CI machine; softpipe on request) and the EGL device platform
// (EGL_EXT_device_enumeration + EGL_EXT_platform_device), where a device is picked by index. A missing EGL,
// platform, GL version or extension throws pvtc::UnsupportedError saying what is missing and what to
// install. One context per thread; it is made current on creation.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/gl_features.h"
#include "gpu/mesa_driver.h"

namespace pvtc::gpu {

struct ContextOptions {
  int device = -1;    // >= 0: the EGL device platform, device number `device` (see list_egl_devices())
  bool debug = true;  // a debug context with a synchronous KHR_debug callback (errors name the call)
  MesaDriver driver = MesaDriver::Auto;  // Llvmpipe or Softpipe: surfaceless only (device must be -1)
};

struct EglDeviceInfo {
  int index = 0;
  std::string extensions;  // the device's EGL extensions
  std::string drm_device;  // e.g. /dev/dri/card0 (empty if the device has none, like Mesa's software device)
  bool software = false;   // EGL_MESA_device_software: llvmpipe
};

// The EGL devices; throws UnsupportedError if EGL cannot enumerate devices.
std::vector<EglDeviceInfo> list_egl_devices();

struct GlInfo {
  std::string platform;  // "surfaceless" or "device N"
  std::string egl_version, egl_vendor;
  std::string vendor, renderer, version, glsl_version;
  std::vector<std::string> extensions;
  GlFeatures features;  // what the GL path uses of this context
  bool has_extension(std::string_view name) const;
  bool is_llvmpipe() const { return renderer.find("llvmpipe") != std::string::npos; }
  bool is_softpipe() const { return renderer.find("softpipe") != std::string::npos; }
};

// Tag: wrap the OpenGL context already current on this thread (a window's, made by GLFW) instead of making one.
struct AdoptCurrentContext {
  std::string platform;  // how it was made, for info().platform, e.g. "GLFW window (GLX)"
  bool debug = true;
};

class GlContext {
 public:
  explicit GlContext(const ContextOptions& options = {});
  // Checks OpenGL 3.3 and fills info() like the EGL path; owns nothing, make_current() does nothing (the
  // creator keeps the context current on this thread and destroys it after this object).
  explicit GlContext(const AdoptCurrentContext& adopt);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlInfo& info() const;
  void make_current();
  // Throws UnsupportedError naming the extension and the renderer.
  void require_extension(std::string_view name, std::string_view why) const;

 private:
  struct Impl;
  static void query_current(Impl& m, bool debug);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pvtc::gpu
