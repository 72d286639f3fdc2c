# The pvtc executable: one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
add_executable(pvtc main.cpp progress_bar.cpp scene_options.cpp ${command_sources})
target_compile_definitions(pvtc PRIVATE PVTC_VERSION="${PROJECT_VERSION}")
target_include_directories(pvtc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pvtc PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb ${PVTC_ALL_LIBRARIES})
install(TARGETS pvtc RUNTIME DESTINATION bin)
