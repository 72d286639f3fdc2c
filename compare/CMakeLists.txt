# compare/: images and image metrics only (SPEC §9). Depends on util/ and libpng; OpenImageIO, for the image
# formats other than PNG, is the module `image` (compare/image_module.h).
pvtc_add_library(compare
  SOURCES image.cpp image_io.cpp png_io.cpp thresholds.cpp metrics.cpp ssim.cpp error_maps.cpp report.cpp
          json_report.cpp
  PUBLIC_DEPS pvtc::util
  PRIVATE_DEPS PNG::PNG nlohmann_json::nlohmann_json)
pvtc_add_module(image ENTRY image_module.cpp SOURCES image_oiio.cpp LIBS pvtc::compare OpenImageIO::OpenImageIO)

pvtc_add_tests(compare_tests
  SOURCES image_test.cpp png_io_test.cpp metrics_test.cpp ssim_test.cpp error_maps_test.cpp oiio_agreement_test.cpp
  LIBS pvtc::compare pvtc_image_impl OpenImageIO::OpenImageIO)
if(TARGET compare_tests)
  # ssim_test.cpp runs compare/ssim_skimage.py with the system python (/usr/bin/python3, python3-skimage).
  target_compile_definitions(compare_tests PRIVATE PVTC_COMPARE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
