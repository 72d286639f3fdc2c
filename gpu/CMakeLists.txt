# gpu/: the headless EGL/OpenGL 4.5 path and the driver probes that compare it with reference/.
pvtc_add_library(gpu
  SOURCES context.cpp gl_error.cpp gl_objects.cpp sample_pass.cpp probe.cpp probe_inputs.cpp probe_filter.cpp
          probe_layer.cpp probe_blend.cpp probe_s3tc.cpp probe_fp32.cpp mesa_encoder.cpp volume_texture.cpp slice_renderer.cpp
          probe_report.cpp
  PUBLIC_DEPS pvtc::reference pvtc::codec pvtc::util PkgConfig::EPOXY
  PRIVATE_DEPS PkgConfig::EGL nlohmann_json::nlohmann_json)

# Tests that need a GL context (label gl): on llvmpipe they assert the SPEC §7 models bit for bit. They fail,
# never skip, where EGL or GL 4.5 is missing.
pvtc_add_tests(gpu_gl_tests
  SOURCES context_test.cpp probe_test.cpp mesa_encoder_test.cpp volume_texture_test.cpp slice_renderer_test.cpp
          render_matrix_test.cpp simple_scenes_test.cpp
  LIBS pvtc::gpu
  LABELS gl)
