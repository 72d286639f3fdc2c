# data/: the built-in synthetic data sets (generators/, see generators/datasets.h) and resampling.
pvtc_add_library(data
  SOURCES generators/datasets.cpp generators/noise.cpp generators/vortex.cpp generators/jet.cpp
          generators/head.cpp generators/marschner_lobb.cpp generators/resample.cpp
  PUBLIC_DEPS pvtc::codec pvtc::io pvtc::util
  PRIVATE_DEPS TBB::tbb)
# pvtc_add_library installs the headers of data/ itself; the generators' headers live one level down.
file(GLOB data_generator_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/generators/*.h")
list(FILTER data_generator_headers EXCLUDE REGEX "_test\\.h$")
install(FILES ${data_generator_headers} DESTINATION include/pvtc/data/generators)
pvtc_add_tests(data_tests
  SOURCES generators/generators_test.cpp generators/resample_test.cpp generators/noise_test.cpp
  LIBS pvtc::data)

# data/tf/ holds the transfer-function presets (JSON); reference/ compiles them in.
