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
# The inputs the fuzz targets found inside the libraries (fuzz/library-findings/, docs/fuzzing.md), each
# refused with exit 4 within 20 s and 512 MiB: in-process they abort, crash, run for minutes or take
# gigabytes.
add_test(NAME mutation:library_findings
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/importer_mutants.py
                 --pvtc $<TARGET_FILE:pvtc> --samples $<TARGET_FILE:pvtc_io_samples_tool>
                 --seeds $<TARGET_FILE:pvtc_fuzz_seeds> --time-limit 20
                 --findings ${PROJECT_SOURCE_DIR}/fuzz/library-findings)
set_tests_properties(mutation:library_findings PROPERTIES LABELS "mutation;cli" TIMEOUT 600)
