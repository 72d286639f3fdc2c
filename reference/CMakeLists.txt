# reference/: the CPU models of the GL path's arithmetic (SPEC §7, §8) and the scene description both
# renderers share. Depends on codec/ and util/ only.

# The transfer-function presets of data/tf/ are compiled in, so a preset name works from any directory.
file(GLOB pvtc_tf_presets CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/data/tf/*.json")
set(PVTC_TF_PRESETS "")
foreach(preset ${pvtc_tf_presets})
  get_filename_component(preset_name ${preset} NAME_WE)
  file(READ ${preset} preset_text)
  string(APPEND PVTC_TF_PRESETS "    {\"${preset_name}\", R\"pvtc_json(${preset_text})pvtc_json\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset})
endforeach()
configure_file(transfer_presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/transfer_presets.cpp @ONLY)

pvtc_add_library(reference
  SOURCES driver_model.cpp stage_model.cpp driver_defect.cpp pipeline.cpp fixed8_filter.cpp exact_filter.cpp float32_filter.cpp filter_bounds.cpp transfer_table.cpp transfer_function.cpp scene.cpp slice_geometry.cpp
          renderer.cpp packet_loop_sse2.cpp packet_loop_avx2.cpp empty_space.cpp embree_range.cpp ideal_renderer.cpp linearity.cpp trace.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/transfer_presets.cpp
  PUBLIC_DEPS pvtc::codec pvtc::util
  PRIVATE_DEPS nlohmann_json::nlohmann_json TBB::tbb)
# --slice-range embree: Embree is loaded only by the renders that ask for it (reference/embree_module.h).
pvtc_add_module(embree ENTRY embree_module.cpp SOURCES embree_scene.cpp LIBS pvtc::util embree)

pvtc_add_tests(reference_tests
  SOURCES driver_model_test.cpp fixed8_filter_test.cpp exact_filter_test.cpp float32_filter_test.cpp filter_bounds_test.cpp layer_select_test.cpp output_conversion_test.cpp
          blend_test.cpp transfer_table_test.cpp transfer_function_test.cpp scene_test.cpp slice_geometry_test.cpp
          renderer_test.cpp softpipe_tile_cache_test.cpp empty_space_test.cpp frame_group_test.cpp ideal_renderer_test.cpp linearity_test.cpp trace_test.cpp
  LIBS pvtc::reference)
