# End-to-end tests: each script drives the built `pvtc` binary like a user would.
file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.sh")
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli:${name} COMMAND bash ${script} $<TARGET_FILE:pvtc>)
  set_tests_properties(cli:${name} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
