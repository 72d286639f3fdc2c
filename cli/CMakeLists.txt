# The pvtc executable: one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
# The window of pvtc play (cli/play_window.cpp): GLFW 3 from Debian's libglfw3-dev.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
add_executable(pvtc main.cpp gl_options.cpp progress_bar.cpp scene_options.cpp play_window.cpp ${command_sources})
target_compile_definitions(pvtc PRIVATE PVTC_VERSION="${PROJECT_VERSION}")
target_include_directories(pvtc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pvtc PRIVATE PkgConfig::GLFW3 CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb ${PVTC_ALL_LIBRARIES})
install(TARGETS pvtc RUNTIME DESTINATION bin)
