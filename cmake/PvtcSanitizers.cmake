# PVTC_SANITIZE: build everything with the compiler's sanitizers (scripts/run-sanitizers.sh, docs/robustness.md).
#   ""/OFF  no sanitizers (the default)
#   ON      address,undefined (AddressSanitizer with LeakSanitizer, UndefinedBehaviorSanitizer)
#   LIST    any other value is passed to -fsanitize= as given, e.g. "address" or "undefined"
# Undefined behaviour aborts at the first finding (-fno-sanitize-recover) so a test cannot pass over it.
set(PVTC_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (ON means address,undefined)")

if(PVTC_SANITIZE)
  set(pvtc_sanitizers "${PVTC_SANITIZE}")
  if(PVTC_SANITIZE STREQUAL "ON" OR PVTC_SANITIZE STREQUAL "1" OR PVTC_SANITIZE STREQUAL "TRUE")
    set(pvtc_sanitizers "address,undefined")
  endif()
  message(STATUS "pvtc: sanitizers ${pvtc_sanitizers}")
  add_compile_options(-fsanitize=${pvtc_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${pvtc_sanitizers})
  set(PVTC_SANITIZE_FLAGS "-fsanitize=${pvtc_sanitizers}")

  # The libraries are static and instrumented, so whatever links them (tests/install's consumer of the
  # installed package too) needs the sanitizer runtimes: carry the flag in their exported link interface.
  function(pvtc_sanitize_link_interface)
    get_property(libs GLOBAL PROPERTY PVTC_LIBRARIES)
    foreach(lib ${libs})
      target_link_options(${lib} INTERFACE ${PVTC_SANITIZE_FLAGS})
    endforeach()
  endfunction()
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL pvtc_sanitize_link_interface)
endif()
