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
