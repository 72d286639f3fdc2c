# pvtc_add_library(NAME SOURCES... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#   Defines target pvtc_NAME with alias pvtc::NAME and export name NAME. Headers are included as
#   "NAME/header.h" from the source root, and as the same path under include/pvtc once installed.
function(pvtc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pvtc_${name} ${ARG_SOURCES})
  add_library(pvtc::${name} ALIAS pvtc_${name})
  set_target_properties(pvtc_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME pvtc_${name})
  target_include_directories(pvtc_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pvtc>)
  target_link_libraries(pvtc_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY PVTC_LIBRARIES pvtc_${name})
  file(GLOB headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
  list(FILTER headers EXCLUDE REGEX "_test\\.h$")
  install(FILES ${headers} DESTINATION include/pvtc/${name})
endfunction()

# pvtc_add_tests(NAME SOURCES... LIBS... [LABELS ...])
#   One Catch2 executable per folder, linked with the shared main; each TEST_CASE becomes a CTest test.
function(pvtc_add_tests name)
  if(NOT PVTC_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pvtc_test_main ${ARG_LIBS})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
  # Labels are set once CTest has discovered the tests: catch_discover_tests' PROPERTIES flattens a list
  # value, so a second label would be lost there.
  set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${label_script}"
       "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
endfunction()
