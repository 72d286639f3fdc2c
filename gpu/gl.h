// The one way gpu/ includes OpenGL: libepoxy's dispatch (it resolves every entry point through EGL).
// EGL's own headers are included only by context.cpp, after this one (the two disagree on
// khrplatform's types when EGL comes first).
#pragma once

#include <epoxy/gl.h>
