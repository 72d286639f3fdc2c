// The GL context of the gl-labelled tests: llvmpipe, through Mesa's software EGL device when EGL lists one
// (so a machine with a GPU still tests llvmpipe), else the surfaceless platform. A missing EGL or GL 4.5
// fails the test with what to install; it never skips.
#pragma once

#include "gpu/context.h"

namespace pvtc::gpu::test {

GlContext& llvmpipe_context();

}  // namespace pvtc::gpu::test
