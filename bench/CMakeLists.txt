# Benchmarks: each bench/*_bench.cpp is one executable linked with every pvtc library; scripts in
# bench/ run them and write results into docs/. Benchmarks are not tests: nothing here runs in CTest.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json ${PVTC_ALL_LIBRARIES})
  if(TARGET PkgConfig::SQUISH)
    target_link_libraries(${name} PRIVATE PkgConfig::SQUISH)
  endif()
endforeach()

# The process timer of bench/oneshot.sh (wall clock and CPU time of one process, spawned without a shell).
add_executable(process_time process_time.cpp)
