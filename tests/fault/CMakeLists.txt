# Fault injection (docs/robustness.md): each script drives the built `pvtc` into a failure a user meets
# (full disk, a killed process, no GL driver) and fails if the behaviour it pins regresses. Label fault
# (plus cli, as they run the tool); "# ctest-labels: gl" lines add labels as in tests/cli.

# The LD_PRELOAD shim of fsync_fails.sh, built without sanitizers: it only wraps two libc calls.
add_library(pvtc_fail_fsync MODULE fail_fsync.c)
target_link_libraries(pvtc_fail_fsync PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pvtc_fail_fsync PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "" PREFIX "lib")
# The LD_PRELOAD shim of no_direct_io.sh: every open with O_DIRECT fails with EINVAL.
add_library(pvtc_no_direct_io MODULE no_direct_io.c)
target_link_libraries(pvtc_no_direct_io PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pvtc_no_direct_io PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "" PREFIX "lib")
# The LD_PRELOAD shim of no_module.sh: the dlopen of one module fails.
add_library(pvtc_no_module MODULE no_module.c)
target_link_libraries(pvtc_no_module PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pvtc_no_module PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "" PREFIX "lib")
# The LD_PRELOAD shim of disk_full_stream.sh: a disk that fills (write and pwrite fail with ENOSPC).
add_library(pvtc_disk_full MODULE disk_full.c)
target_link_libraries(pvtc_disk_full PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pvtc_disk_full PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "" PREFIX "lib")
# The LD_PRELOAD library of seeded GL faults (gl_faults.cpp; gl_faults.sh, scripts/fault-table.sh).
add_library(pvtc_gl_faults MODULE gl_faults.cpp)
target_link_libraries(pvtc_gl_faults PRIVATE PkgConfig::EPOXY)
set_target_properties(pvtc_gl_faults PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "" PREFIX "lib")

file(GLOB fault_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.sh")
list(FILTER fault_tests EXCLUDE REGEX "/lib\\.sh$")
foreach(script ${fault_tests})
  get_filename_component(name ${script} NAME_WE)
  file(STRINGS ${script} label_lines REGEX "^# ctest-labels: ")
  set(labels fault cli)
  foreach(line ${label_lines})
    string(REGEX REPLACE "^# ctest-labels: " "" extra "${line}")
    list(APPEND labels ${extra})
  endforeach()
  add_test(NAME fault:${name} COMMAND bash ${script} $<TARGET_FILE:pvtc> $<TARGET_FILE:pvtc_fail_fsync>
                                              $<TARGET_FILE:pvtc_no_direct_io> $<TARGET_FILE:pvtc_gl_faults>
                                              $<TARGET_FILE:pvtc_no_module> $<TARGET_FILE:pvtc_disk_full>)
  set_tests_properties(fault:${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
endforeach()
