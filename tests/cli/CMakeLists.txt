# End-to-end tests (lib.sh holds their shared set-up): each script drives the built `pvtc` binary like a user would. A script may name extra
# CTest labels in a line "# ctest-labels: gl;conformance" (every script has the label cli).
file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.sh")
list(REMOVE_ITEM cli_tests "${CMAKE_CURRENT_SOURCE_DIR}/lib.sh")  # sourced by the others, not a test
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  file(STRINGS ${script} label_lines REGEX "^# ctest-labels: ")
  set(labels cli)
  foreach(line ${label_lines})
    string(REGEX REPLACE "^# ctest-labels: " "" extra "${line}")
    list(APPEND labels ${extra})
  endforeach()
  add_test(NAME cli:${name} COMMAND bash ${script} $<TARGET_FILE:pvtc>)
  # No display reaches the tests: `pvtc play` (window auto by default) stays headless on a desktop too;
  # play_window.sh starts its own X server.
  set_tests_properties(cli:${name} PROPERTIES LABELS "${labels}" TIMEOUT 600 ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")
endforeach()

# The full conformance suite (data/suites/full.json) as PVTC_CONFORM_FULL_SHARDS shards per driver, so that a
# farm runs them on several machines (`ctest -L conform-full -I K,,N`, docs/conformance.md "Sharding"). Each
# shard writes its JUnit file to conform-full/DRIVER-KofN/junit.xml in the build tree. Label conform-full
# (and conform-full-DRIVER, softpipe): the sanitizer build leaves it out (scripts/run-sanitizers.sh).
set(PVTC_CONFORM_FULL_SHARDS 4 CACHE STRING "Shards per driver of the full conformance suite (CTest conform-full)")
set(shards ${PVTC_CONFORM_FULL_SHARDS})
foreach(driver llvmpipe softpipe)
  set(labels gl conformance conform-full conform-full-${driver})
  if(driver STREQUAL "softpipe")
    list(APPEND labels softpipe)
  endif()
  foreach(k RANGE 1 ${shards})
    set(name conform-full:${driver}:${k}of${shards})
    # Each driver's fails list (data/expectations/): softpipe's known defect is expected, anything else fails.
    add_test(NAME ${name}
             COMMAND $<TARGET_FILE:pvtc> conform --suite full --driver ${driver} --shard ${k}/${shards}
                     --expect ${PROJECT_SOURCE_DIR}/data/expectations/${driver}-mesa-22.3.txt
                     --report ${CMAKE_BINARY_DIR}/conform-full/${driver}-${k}of${shards})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 900 ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")
  endforeach()
endforeach()
# conform_shards.sh checks that these shards' cases add up to the suite's, each once.
set_property(TEST cli:conform_shards APPEND PROPERTY ENVIRONMENT
             "PVTC_CTEST_DIR=${CMAKE_BINARY_DIR}" "PVTC_CONFORM_FULL_SHARDS=${shards}")
