// The one Catch2 main shared by every folder's test executable.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
