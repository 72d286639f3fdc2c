pvtc_add_library(util SOURCES atomic_file.cpp)
pvtc_add_tests(util_tests SOURCES atomic_file_test.cpp checked_test.cpp LIBS pvtc::util)
