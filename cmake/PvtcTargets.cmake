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
  add_dependencies(${name} pvtc_modules)  # the code under test may load any of them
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

# pvtc_add_module(NAME ENTRY entry.cpp SOURCES... LIBS...)
#   A part that needs a large library (util/module.h), built three ways from the same code:
#   - pvtc_NAME_impl, a static library of SOURCES linking LIBS (tests call its functions directly);
#   - pvtc_module_NAME, the module libpvtc_module_NAME.so in PVTC_MODULE_OUTPUT_DIR (installed under
#     LIBDIR/pvtc), which programs load on first use: only its entry function is exported, and the project
#     code it holds stays its own (--exclude-libs);
#   - pvtc_builtin_NAME, the entry as an object library that registers the module in whatever links it (fuzz
#     targets: no dlopen, so the fuzzer's coverage and sanitizers see one program).
function(pvtc_add_module name)
  cmake_parse_arguments(ARG "" "ENTRY" "SOURCES;LIBS" ${ARGN})
  add_library(pvtc_${name}_impl STATIC ${ARG_SOURCES})
  target_include_directories(pvtc_${name}_impl PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(pvtc_${name}_impl PUBLIC ${ARG_LIBS})

  add_library(pvtc_module_${name} MODULE ${ARG_ENTRY})
  target_link_libraries(pvtc_module_${name} PRIVATE pvtc_${name}_impl)
  set_target_properties(pvtc_module_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PVTC_MODULE_OUTPUT_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(pvtc_module_${name} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  install(TARGETS pvtc_module_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/pvtc)
  add_dependencies(pvtc_modules pvtc_module_${name})

  add_library(pvtc_builtin_${name} OBJECT ${ARG_ENTRY})
  target_compile_definitions(pvtc_builtin_${name} PRIVATE PVTC_MODULE_BUILTIN)
  target_link_libraries(pvtc_builtin_${name} PUBLIC pvtc_${name}_impl)
  set_property(GLOBAL APPEND PROPERTY PVTC_MODULE_TARGETS pvtc_${name}_impl pvtc_module_${name}
               pvtc_builtin_${name})
endfunction()
