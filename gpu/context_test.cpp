#include <cstdlib>
#include <memory>
#include <string_view>

#include <catch2/catch.hpp>

#include "gpu/context.h"
#include "gpu/gl.h"
#include "gpu/gl_error.h"
#include "gpu/gl_test_context.h"
#include "util/error.h"

namespace pvtc::gpu::test {

namespace {

bool softpipe_requested() {
  const char* d = std::getenv("PVTC_TEST_DRIVER");
  return d && std::string_view(d) == "softpipe";
}

}  // namespace

const reference::DriverModel& context_model() {
  return reference::driver_model(softpipe_requested() ? "softpipe" : "llvmpipe");
}

GlContext& gl_context() {
  static std::unique_ptr<GlContext> ctx;
  if (!ctx) {
    ContextOptions opt;
    if (softpipe_requested()) {
      opt.driver = MesaDriver::Softpipe;
    } else {
      try {
        for (const auto& d : list_egl_devices())
          if (d.software) opt.device = d.index;
      } catch (const UnsupportedError&) {
        // No device enumeration: the surfaceless platform below.
      }
    }
    try {
      ctx = std::make_unique<GlContext>(opt);
    } catch (const std::exception& e) {
      FAIL("the gl tests need a headless OpenGL context through EGL: "
           << e.what() << "\n(Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)");
    }
    const std::string want(context_model().name);
    if (ctx->info().renderer.find(want) == std::string::npos)
      FAIL("the gl tests assert " << want << "'s arithmetic, but the context's renderer is '" << ctx->info().renderer
                                  << "' (unset GALLIUM_DRIVER / MESA_LOADER_DRIVER_OVERRIDE)");
  }
  ctx->make_current();
  return *ctx;
}

}  // namespace pvtc::gpu::test

using namespace pvtc::gpu;

TEST_CASE("the surfaceless platform gives an OpenGL 4.5 core context", "[gl]") {
  try {
    GlContext ctx;
    CHECK(ctx.info().platform == "surfaceless");
    CHECK(ctx.info().version.rfind("4.", 0) == 0);
    CHECK(epoxy_gl_version() >= 45);
    CHECK(ctx.info().has_extension("GL_KHR_debug"));
  } catch (const pvtc::UnsupportedError& e) {
    FAIL("no headless OpenGL 4.5 through EGL's surfaceless platform: " << e.what());
  }
}

TEST_CASE("EGL devices are listed and an index beyond them is a usage error", "[gl]") {
  const auto devices = list_egl_devices();
  REQUIRE(!devices.empty());
  ContextOptions opt;
  opt.device = int(devices.size());
  CHECK_THROWS_AS(GlContext(opt), pvtc::UsageError);
}

TEST_CASE("a GL error becomes an exception naming the call and the error", "[gl]") {
  test::gl_context();
  try {
    PVTC_GL(glBindTexture(0x1234, 0));
    FAIL("no exception");
  } catch (const GlError& e) {
    CHECK_THAT(e.what(), Catch::Contains("glBindTexture(0x1234, 0)") && Catch::Contains("GL_INVALID_ENUM"));
  }
  PVTC_GL(glBindTexture(GL_TEXTURE_2D, 0));  // the error state is clear again
}
