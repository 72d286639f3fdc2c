#include "gpu/context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include "gpu/gl.h"
// EGL after epoxy's GL header (see gpu/gl.h).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "gpu/gl_error.h"
#include "util/error.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#endif

namespace pvtc::gpu {
namespace {

constexpr const char* kInstallHint =
    "install Mesa's EGL and drivers (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)";

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
  }
  return "EGL error " + std::to_string(e);
}

bool has_word(const char* list, std::string_view word) {
  if (!list) return false;
  std::string_view s(list);
  for (size_t pos = 0; pos < s.size();) {
    size_t end = s.find(' ', pos);
    if (end == std::string_view::npos) end = s.size();
    if (s.substr(pos, end - pos) == word) return true;
    pos = end + 1;
  }
  return false;
}

const char* client_extensions() {
  const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!ext)
    throw UnsupportedError(std::string("EGL has no client extensions (EGL 1.5 / EGL_EXT_client_extensions needed "
                                       "for headless rendering); ") +
                           kInstallHint);
  return ext;
}

std::vector<EGLDeviceEXT> egl_devices() {
  const char* ext = client_extensions();
  if (!has_word(ext, "EGL_EXT_device_enumeration") || !has_word(ext, "EGL_EXT_platform_device"))
    throw UnsupportedError(std::string("EGL cannot enumerate devices (EGL_EXT_device_enumeration and "
                                       "EGL_EXT_platform_device missing); use the default surfaceless platform or ") +
                           kInstallHint);
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!query_devices) throw UnsupportedError("EGL lists EGL_EXT_device_enumeration but has no eglQueryDevicesEXT");
  EGLint n = 0;
  if (!query_devices(0, nullptr, &n)) throw UnsupportedError("eglQueryDevicesEXT failed");
  std::vector<EGLDeviceEXT> devices(size_t(std::max(n, 0)));
  if (n > 0 && !query_devices(n, devices.data(), &n)) throw UnsupportedError("eglQueryDevicesEXT failed");
  devices.resize(size_t(n));
  return devices;
}

// eglTerminate ends a display for every context on it: count the users of each display.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

#if defined(__SANITIZE_ADDRESS__)
// Sanitizer builds only: Mesa keeps a little per-process state in its DRI driver and vendor libraries and
// unloads them at eglTerminate (or glvnd at exit), so LeakSanitizer, which looks at exit, found that state
// unreachable and could not even name the module. Pinning the loaded GL driver libraries (RTLD_NODELETE)
// keeps their globals, and so that state, reachable.
void pin_gl_drivers() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        const char* n = info->dlpi_name;
        if (n && (std::strstr(n, "/dri/") || std::strstr(n, "libEGL_") || std::strstr(n, "libGLX_") ||
                  std::strstr(n, "libgallium")))
          dlopen(n, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}
#else
void pin_gl_drivers() {}
#endif

void debug_callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* message,
                    const void* user) {
  if (type == GL_DEBUG_TYPE_ERROR)
    record_debug_message(std::string(message, length > 0 ? size_t(length) : std::strlen(message)));
}

// Asks for a core context of one version; EGL_NO_CONTEXT if the driver has none. Mesa's EGL refuses the
// debug and profile-mask attributes for softpipe (EGL_BAD_ATTRIBUTE, measured with Mesa 22.3), so they are
// dropped in turn: core is EGL's default profile for 3.2 and later, and KHR_debug reports errors in a
// context without the debug flag too.
EGLContext create_core_context(EGLDisplay display, EGLConfig config, int major, int minor, bool debug) {
  const EGLint with_debug[] = {EGL_CONTEXT_MAJOR_VERSION,
                               major,
                               EGL_CONTEXT_MINOR_VERSION,
                               minor,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_CONTEXT_OPENGL_DEBUG,
                               debug ? EGL_TRUE : EGL_FALSE,
                               EGL_NONE};
  const EGLint with_profile[] = {
      EGL_CONTEXT_MAJOR_VERSION,           major,   EGL_CONTEXT_MINOR_VERSION, minor, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  const EGLint plain[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor, EGL_NONE};
  for (const EGLint* attribs : {with_debug, with_profile, plain}) {
    const EGLContext c = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (c != EGL_NO_CONTEXT) return c;
  }
  return EGL_NO_CONTEXT;
}

// Mesa reads these when the process first initialises a display: a later request cannot change the driver
// (GlContext then checks the renderer it got).
void select_mesa_driver(MesaDriver d) {
  if (d == MesaDriver::Auto) return;
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  setenv("GALLIUM_DRIVER", std::string(to_string(d)).c_str(), 1);
}

}  // namespace

std::vector<EglDeviceInfo> list_egl_devices() {
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  std::vector<EglDeviceInfo> out;
  const auto devices = egl_devices();
  for (size_t i = 0; i < devices.size(); ++i) {
    EglDeviceInfo d;
    d.index = int(i);
    if (query_string) {
      const char* ext = query_string(devices[i], EGL_EXTENSIONS);
      d.extensions = ext ? ext : "";
      d.software = has_word(ext, "EGL_MESA_device_software");
      if (has_word(ext, "EGL_EXT_device_drm"))
        if (const char* f = query_string(devices[i], EGL_DRM_DEVICE_FILE_EXT)) d.drm_device = f;
    }
    out.push_back(d);
  }
  return out;
}

bool GlInfo::has_extension(std::string_view name) const {
  for (const auto& e : extensions)
    if (e == name) return true;
  return false;
}

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  bool adopted = false;  // someone else's context: nothing to destroy (display and context stay empty)
  GlInfo info;

  ~Impl() {
    if (context != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == context) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    if (display != EGL_NO_DISPLAY) {
      std::lock_guard lock(g_display_mutex);
      if (--g_display_users[display] == 0) {
        g_display_users.erase(display);
        eglTerminate(display);
      }
    }
    // EGL keeps per-thread state (current API, last error) until the thread ends or releases it; the main
    // thread never ends before exit, so LeakSanitizer reported it. Releasing is harmless and idempotent.
    if (!adopted) eglReleaseThread();
  }
};

GlContext::GlContext(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const char* client = client_extensions();
  if (options.driver != MesaDriver::Auto && options.device >= 0)
    throw FieldError("{driver=" + std::string(to_string(options.driver)) +
                     "} names a Mesa software driver on the surfaceless platform; it does not combine with {device}");
  select_mesa_driver(options.driver);
  if (options.device >= 0) {
    const auto devices = egl_devices();
    if (size_t(options.device) >= devices.size())
      throw UsageError("EGL device " + std::to_string(options.device) + " does not exist (" +
                       std::to_string(devices.size()) + " found; see 'pvtc gpuinfo --list')");
    m.display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[size_t(options.device)], nullptr);
    m.info.platform = "device " + std::to_string(options.device);
  } else {
    if (!has_word(client, "EGL_MESA_platform_surfaceless"))
      throw UnsupportedError(std::string("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); ") +
                             kInstallHint + ", or pick a device with --device N");
    m.display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    m.info.platform = "surfaceless";
  }
  if (m.display == EGL_NO_DISPLAY)
    throw UnsupportedError("eglGetPlatformDisplay(" + m.info.platform + ") failed: " + egl_error_name(eglGetError()) +
                           "; " + kInstallHint);
  EGLint major = 0, minor = 0;
  const bool initialised = eglInitialize(m.display, &major, &minor);
  pin_gl_drivers();
  if (!initialised) {
    const EGLint err = eglGetError();
    eglTerminate(m.display);  // frees what the failed initialisation allocated
    eglReleaseThread();
    m.display = EGL_NO_DISPLAY;
    throw UnsupportedError("eglInitialize(" + m.info.platform + ") failed: " + egl_error_name(err) + "; " +
                           kInstallHint);
  }
  {
    std::lock_guard lock(g_display_mutex);
    ++g_display_users[m.display];
  }
  m.info.egl_version = std::to_string(major) + "." + std::to_string(minor);
  if (const char* v = eglQueryString(m.display, EGL_VENDOR)) m.info.egl_vendor = v;
  const char* dext = eglQueryString(m.display, EGL_EXTENSIONS);
  if (!has_word(dext, "EGL_KHR_surfaceless_context"))
    throw UnsupportedError("the EGL display (" + m.info.platform +
                           ") cannot make a context current without a surface (EGL_KHR_surfaceless_context)");
  if (!eglBindAPI(EGL_OPENGL_API))
    throw UnsupportedError("EGL on " + m.info.platform +
                           " offers no desktop OpenGL (eglBindAPI(EGL_OPENGL_API) "
                           "failed); " +
                           kInstallHint);

  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_word(dext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(m.display, want, &config, 1, &n) || n < 1)
      throw UnsupportedError("the EGL display (" + m.info.platform + ") has no OpenGL config");
  }
  // OpenGL 4.5 where the driver has it, else the 3.3 baseline (softpipe offers no more; asking it for 4.5
  // fails with EGL_BAD_ATTRIBUTE or EGL_BAD_MATCH).
  m.context = create_core_context(m.display, config, 4, 5, options.debug);
  EGLint err = m.context == EGL_NO_CONTEXT ? eglGetError() : EGL_SUCCESS;
  if (m.context == EGL_NO_CONTEXT) m.context = create_core_context(m.display, config, 3, 3, options.debug);
  if (m.context == EGL_NO_CONTEXT) {
    err = eglGetError();
    // Say what the driver does offer: a default context reports its renderer and version.
    std::string offered = "unknown";
    const EGLint plain[] = {EGL_NONE};
    EGLContext any = eglCreateContext(m.display, config, EGL_NO_CONTEXT, plain);
    if (any != EGL_NO_CONTEXT && eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, any)) {
      offered = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", OpenGL " +
                reinterpret_cast<const char*>(glGetString(GL_VERSION));
      eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (any != EGL_NO_CONTEXT) eglDestroyContext(m.display, any);
    throw UnsupportedError("no OpenGL 4.5 or 3.3 core context on " + m.info.platform + " (" + egl_error_name(err) +
                           "; the driver offers: " + offered +
                           "). Needs a driver with OpenGL 3.3 core and "
                           "EXT_texture_compression_s3tc (Mesa's llvmpipe or softpipe, or a GPU driver); check that "
                           "MESA_GL_VERSION_OVERRIDE is not lowering the version");
  }
  make_current();
  query_current(m, options.debug);
  if (options.driver != MesaDriver::Auto && m.info.renderer.find(to_string(options.driver)) == std::string::npos)
    throw UnsupportedError("--driver " + std::string(to_string(options.driver)) + ": the surfaceless platform gave '" +
                           m.info.renderer +
                           "' (Mesa picks one driver per process, when it first starts; is "
                           "another driver's context open, or is this Mesa built without it?). This machine offers " +
                           offered_drivers());
}

GlContext::GlContext(const AdoptCurrentContext& adopt) : impl_(std::make_unique<Impl>()) {
  impl_->adopted = true;
  impl_->info.platform = adopt.platform;
  pin_gl_drivers();  // the window's GLX/EGL driver (sanitizer builds)
  query_current(*impl_, adopt.debug);
}

// Fills info from the current context, checks GL 3.3, decides the features, installs the debug callback.
void GlContext::query_current(Impl& m, bool debug) {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  m.info.vendor = str(GL_VENDOR);
  m.info.renderer = str(GL_RENDERER);
  m.info.version = str(GL_VERSION);
  m.info.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
    m.info.extensions.emplace_back(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))));
  const int version = epoxy_gl_version();
  if (version < 33)
    throw UnsupportedError("the context on " + m.info.platform + " is OpenGL " + m.info.version + " (" +
                           m.info.renderer + "); the GL path needs OpenGL 3.3 core");
  m.info.features = detect_features(version, m.info.extensions, baseline_requested());
  set_current_features(&m.info.features);
  if (debug && m.info.features.debug_output) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debug_callback, nullptr);
  }
  while (glGetError() != GL_NO_ERROR) {
  }
}

GlContext::~GlContext() {
  if (current_features_if_any() == &impl_->info.features) set_current_features(nullptr);
}

const GlInfo& GlContext::info() const { return impl_->info; }

void GlContext::make_current() {
  set_current_features(&impl_->info.features);
  if (impl_->adopted) return;
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
    throw UnsupportedError("eglMakeCurrent failed on " + impl_->info.platform + ": " + egl_error_name(eglGetError()));
}

void GlContext::require_extension(std::string_view name, std::string_view why) const {
  if (!impl_->info.has_extension(name))
    throw UnsupportedError(impl_->info.renderer + " lacks " + std::string(name) + " (needed for " + std::string(why) +
                           ")");
}

}  // namespace pvtc::gpu
