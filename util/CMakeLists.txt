# The build id a module must match (util/module.h module_build_id): made once per build tree, at its first
# configure, and kept in the cache, so a program accepts only the modules built beside it. Only the generated
# build_id.cpp holds it: a new tree recompiles that one file.
if(NOT PVTC_BUILD_ID)
  string(TIMESTAMP pvtc_build_time "%Y%m%dT%H%M%SZ" UTC)
  string(RANDOM LENGTH 12 ALPHABET 0123456789abcdef pvtc_build_random)
  set(PVTC_BUILD_ID "${pvtc_build_time}-${pvtc_build_random}" CACHE INTERNAL "the module build id of this tree")
endif()
configure_file(build_id.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp @ONLY)
pvtc_add_library(util SOURCES atomic_file.cpp error.cpp isolated.cpp module.cpp text_file.cpp ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
# Where modules are looked for: LIBDIR/pvtc beside the running program's bin/, the build tree, then the
# configured prefix's LIBDIR/pvtc.
target_compile_definitions(pvtc_util PUBLIC PVTC_MODULE_VERSION="${PROJECT_VERSION}")
set_source_files_properties(module.cpp PROPERTIES COMPILE_DEFINITIONS
  "PVTC_BUILD_MODULE_DIR=\"${PVTC_MODULE_OUTPUT_DIR}\";PVTC_INSTALL_MODULE_SUBDIR=\"${CMAKE_INSTALL_LIBDIR}/pvtc\";PVTC_INSTALL_MODULE_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/pvtc\"")
pvtc_add_tests(util_tests SOURCES atomic_file_test.cpp checked_test.cpp isolated_test.cpp module_test.cpp name_table_test.cpp text_file_test.cpp LIBS pvtc::util)
