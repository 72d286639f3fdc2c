# A project outside the tree that finds the installed package and links its libraries.
cmake_minimum_required(VERSION 3.25)
project(pvtc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(pvtc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pvtc::codec pvtc::container)
