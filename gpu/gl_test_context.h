// The GL context of the gl-labelled tests and the driver model the reference follows on it: Mesa's
// llvmpipe by default, through Mesa's software EGL device when EGL lists one (so a machine with a GPU still
// tests llvmpipe), else the surfaceless platform; softpipe (surfaceless) with PVTC_TEST_DRIVER=softpipe,
// which CTest sets for the second run of the tests tagged [softpipe]. A missing EGL or GL fails the test
// with what to install; it never skips.
#pragma once

#include "gpu/context.h"
#include "reference/driver_model.h"

namespace pvtc::gpu::test {

GlContext& gl_context();
const reference::DriverModel& context_model();

}  // namespace pvtc::gpu::test
