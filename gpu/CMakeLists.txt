# gpu/: the headless EGL/OpenGL path (4.5, or the 3.3 core baseline) and the driver probes that compare it with reference/.
pvtc_add_library(gpu
  SOURCES context.cpp gl_error.cpp gl_features.cpp gl_objects.cpp sample_pass.cpp probe_result.cpp probe_inputs.cpp probe_filter.cpp
          probe_layer.cpp probe_blend.cpp probe_readback.cpp probe_s3tc.cpp probe_fp32.cpp driver_identification.cpp mesa_encoder.cpp volume_texture.cpp slice_renderer.cpp
          probe_report.cpp probe_table.cpp mesa_driver.cpp probe_astc.cpp probe_astc_blocks.cpp
  PUBLIC_DEPS pvtc::reference pvtc::codec pvtc::util PkgConfig::EPOXY
  PRIVATE_DEPS PkgConfig::EGL nlohmann_json::nlohmann_json)

# Probe verdicts and the driver identification, without a GL context.
pvtc_add_tests(gpu_tests
  SOURCES probe_verdict_test.cpp probe_inputs_test.cpp
  LIBS pvtc::gpu)

# Tests that need a GL context (label gl): on llvmpipe they assert the SPEC §7 models bit for bit. They fail,
# never skip, where EGL or GL is missing. Those tagged [softpipe] run a second time on Mesa's softpipe
# (label softpipe; SPEC §11), where they assert the softpipe driver model (gpu/gl_test_context.h).
pvtc_add_tests(gpu_gl_tests
  SOURCES context_test.cpp probe_test.cpp mesa_encoder_test.cpp volume_texture_test.cpp slice_renderer_test.cpp
          render_matrix_test.cpp render_astc_test.cpp simple_scenes_test.cpp
  LIBS pvtc::gpu
  LABELS gl)
if(PVTC_BUILD_TESTS)
  add_test(NAME gpu_gl_tests:softpipe COMMAND gpu_gl_tests "[softpipe]")
  set_tests_properties(gpu_gl_tests:softpipe PROPERTIES ENVIRONMENT "PVTC_TEST_DRIVER=softpipe" LABELS "gl;softpipe"
                       TIMEOUT 900)
endif()
