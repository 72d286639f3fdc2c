# conform_gl/: the OpenGL implementation the conformance runner judges (conform::Backend over gpu/'s slice
# renderer and probes), for the gl module (cli/gl/module.h) and the Python module; conform/ itself calls no GL.
pvtc_add_library(conform_gl
  SOURCES gl_backend.cpp
  PUBLIC_DEPS pvtc::conform pvtc::gpu
  PRIVATE_DEPS pvtc::util)

# The conformance runner on a GL context (llvmpipe): fails, never skips, without one (docs/gpu.md). The
# [softpipe] cases run a second time on softpipe.
pvtc_add_tests(conform_gl_tests
  SOURCES conform_gl_test.cpp
  LIBS pvtc::conform_gl pvtc::conform
  LABELS gl conformance)
if(PVTC_BUILD_TESTS)
  add_test(NAME conform_gl_tests:softpipe COMMAND conform_gl_tests "[softpipe]")
  set_tests_properties(conform_gl_tests:softpipe PROPERTIES ENVIRONMENT "PVTC_TEST_DRIVER=softpipe"
                       LABELS "gl;conformance;softpipe" TIMEOUT 600)
endif()
