# Imported targets for Debian libraries whose own CMake packages are broken on Debian 12. Included by the
# build and installed beside pvtcConfig.cmake, so consumers of the installed package get the same targets.
#  - NIfTI: NIFTIConfig.cmake points at /usr/lib/libznz.so.3.0.0, which the package does not ship.
#  - Teem: TeemLibraryDepends.cmake points at the package's build tree (/build/teem-*/.../libteem.so.1.12.0).
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)  # io/ counts a bzip2 NRRD's data before teem allocates them
if(NOT TARGET pvtc_nifti2)
  find_path(PVTC_NIFTI2_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
  find_library(PVTC_NIFTI2_LIBRARY nifti2 REQUIRED)
  find_library(PVTC_ZNZ_LIBRARY znz REQUIRED)
  add_library(pvtc_nifti2 INTERFACE IMPORTED)
  target_include_directories(pvtc_nifti2 INTERFACE ${PVTC_NIFTI2_INCLUDE_DIR})
  target_link_libraries(pvtc_nifti2 INTERFACE ${PVTC_NIFTI2_LIBRARY} ${PVTC_ZNZ_LIBRARY} ZLIB::ZLIB m)
endif()
if(NOT TARGET pvtc_teem)
  find_path(PVTC_TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
  find_library(PVTC_TEEM_LIBRARY teem REQUIRED)
  add_library(pvtc_teem INTERFACE IMPORTED)
  target_include_directories(pvtc_teem INTERFACE ${PVTC_TEEM_INCLUDE_DIR})
  target_link_libraries(pvtc_teem INTERFACE ${PVTC_TEEM_LIBRARY})
endif()
#  - OpenImageIO: OpenImageIO::OpenImageIO names /usr/include/opencv4 among its include directories, which only
#    libopencv-dev provides; CMake refuses a missing path, so it is dropped (OIIO's headers need no OpenCV).
if(TARGET OpenImageIO::OpenImageIO)
  get_target_property(pvtc_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
  if(pvtc_oiio_includes)
    list(FILTER pvtc_oiio_includes EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${pvtc_oiio_includes}")
  endif()
endif()
