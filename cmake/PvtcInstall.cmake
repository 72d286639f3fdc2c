include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(pvtc_libraries GLOBAL PROPERTY PVTC_LIBRARIES)
install(TARGETS ${pvtc_libraries} EXPORT pvtcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT pvtcTargets NAMESPACE pvtc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pvtc)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pvtcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pvtcConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pvtc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pvtcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pvtcConfig.cmake ${PROJECT_BINARY_DIR}/pvtcConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/PvtcSystemLibraries.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pvtc)
