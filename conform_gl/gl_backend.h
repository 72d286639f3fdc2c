// The OpenGL implementation the conformance runner judges (conform::Backend): gpu/'s slice renderer and
// probes on one EGL context. Its own library so that conform/ stays code that knows no GL: the gl module
// (cli/gl/module.h make_backend) and the Python module link it, pvtc does not.
#pragma once

#include <memory>

#include "conform/runner.h"
#include "gpu/context.h"

namespace pvtc::conform_gl {

// A context made as `options` say (pvtc::UnsupportedError where this machine has no such driver).
std::unique_ptr<conform::Backend> make_backend(const gpu::ContextOptions& options);

}  // namespace pvtc::conform_gl
