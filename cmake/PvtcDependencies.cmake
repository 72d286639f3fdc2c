# Every dependency is a Debian 12 package; scripts/setup.sh installs them (the list lives in scripts/packages.txt).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(PNG REQUIRED)
find_package(embree 3 REQUIRED)
find_package(astcenc REQUIRED)   # ARM's ASTC encoder (libastcenc-dev): the ASTC formats' encoder
include(PvtcSystemLibraries)
pkg_check_modules(LZO2 REQUIRED IMPORTED_TARGET lzo2)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(SQUISH IMPORTED_TARGET libsquish)   # benchmark peer only
# Debian 12's libsquish.pc has an empty prefix, so its include directory is "/include", which does not exist and
# fails the generate step; squish.h is in /usr/include, a default path.
if(TARGET PkgConfig::SQUISH)
  get_target_property(pvtc_squish_includes PkgConfig::SQUISH INTERFACE_INCLUDE_DIRECTORIES)
  if(pvtc_squish_includes)
    list(FILTER pvtc_squish_includes EXCLUDE REGEX "^/include$")
    set_target_properties(PkgConfig::SQUISH PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${pvtc_squish_includes}")
  endif()
endif()
if(PVTC_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
