# The shared Catch2 main and helpers for every folder's tests (the tests sit beside the code they pin),
# plus the end-to-end tests of the command-line tool in tests/cli.
add_library(pvtc_test_main STATIC main.cpp support/temp_dir.cpp support/files.cpp support/noisy_blob.cpp)
target_include_directories(pvtc_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pvtc_test_main PUBLIC Catch2::Catch2 ZLIB::ZLIB)

add_subdirectory(cli)
add_subdirectory(fault)   # fault injection: full disk, killed writers, no GL driver
add_subdirectory(mutation) # hostile input to the importers
add_subdirectory(browser) # the conformance report in a real browser

# The libraries install with a CMake package config another project can find.
add_test(NAME install:find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer)
set_tests_properties(install:find_package PROPERTIES LABELS install TIMEOUT 300)
