cmake_minimum_required(VERSION 3.20)
project(Tandem VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TANDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TANDEM_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/TandemDependencies.cmake)
include(cmake/TandemWarnings.cmake)
include(cmake/TandemLayering.cmake)

add_subdirectory(src)
add_subdirectory(render)
# The shipped scenarios keep their paths to the networks (../sumo_networks).
install(DIRECTORY scenarios sumo_networks DESTINATION share/tandem)

if(TANDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TANDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
