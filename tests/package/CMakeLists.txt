cmake_minimum_required(VERSION 3.20)
# A project outside dropgrid that uses its installed CMake package.
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(dropgrid REQUIRED)
add_executable(c main.cpp)
target_link_libraries(c PRIVATE dropgrid::io dropgrid::generators)
