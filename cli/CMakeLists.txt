# The pvtc executable: one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
# The window of pvtc play (cli/play_window.cpp): GLFW 3 from Debian's libglfw3-dev, in the window module
# (cli/window_module.h), which only its header links.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pvtc_add_module(window ENTRY window_module.cpp SOURCES window_glfw.cpp LIBS pvtc::util PkgConfig::GLFW3)
add_executable(pvtc main.cpp gl_options.cpp progress_bar.cpp scene_options.cpp play_window.cpp ${command_sources})
target_compile_definitions(pvtc PRIVATE PVTC_VERSION="${PROJECT_VERSION}")
target_include_directories(pvtc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pvtc PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb ${PVTC_ALL_LIBRARIES})
add_dependencies(pvtc pvtc_modules)
install(TARGETS pvtc RUNTIME DESTINATION bin)
