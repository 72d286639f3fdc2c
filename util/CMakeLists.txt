pvtc_add_library(util SOURCES atomic_file.cpp error.cpp isolated.cpp module.cpp text_file.cpp PRIVATE_DEPS ${CMAKE_DL_LIBS})
# The module ABI (util/module.h) and where modules are looked for: LIBDIR/pvtc beside the running program's
# bin/, the build tree, then the configured prefix's LIBDIR/pvtc.
target_compile_definitions(pvtc_util PUBLIC PVTC_MODULE_VERSION="${PROJECT_VERSION}")
set_source_files_properties(module.cpp PROPERTIES COMPILE_DEFINITIONS
  "PVTC_BUILD_MODULE_DIR=\"${PVTC_MODULE_OUTPUT_DIR}\";PVTC_INSTALL_MODULE_SUBDIR=\"${CMAKE_INSTALL_LIBDIR}/pvtc\";PVTC_INSTALL_MODULE_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/pvtc\"")
pvtc_add_tests(util_tests SOURCES atomic_file_test.cpp checked_test.cpp isolated_test.cpp module_test.cpp name_table_test.cpp text_file_test.cpp LIBS pvtc::util)
