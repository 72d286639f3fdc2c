# Hostile input to the importers (importer_mutants.py, docs/robustness.md "Mutants"): a few hundred
# deterministic mutants per input format through `pvtc encode` and `pvtc import --list`. Label mutation:
# the normal build runs it; the sanitizer build leaves it out (scripts/run-sanitizers.sh), as its pvtc runs
# the same readers that the fuzz targets already run under the sanitizers.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME mutation:importers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/importer_mutants.py
                 --pvtc $<TARGET_FILE:pvtc> --samples $<TARGET_FILE:pvtc_io_samples_tool>
                 --seeds $<TARGET_FILE:pvtc_fuzz_seeds> --jobs 2 --time-limit 20
                 --report ${CMAKE_BINARY_DIR}/mutation/importers.json)
set_tests_properties(mutation:importers PROPERTIES LABELS "mutation;cli" TIMEOUT 900)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/mutation)
