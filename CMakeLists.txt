cmake_minimum_required(VERSION 3.25)
project(texgraph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(TEXGRAPH_BUILD_TESTS "Build the test suite" ON)
option(TEXGRAPH_BUILD_BENCHMARKS "Build benchmarks" ON)
option(TEXGRAPH_BUILD_PYTHON "Build the Python module" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TexgraphDependencies)

# -Wno-restrict: GCC 12 reports false positives inside std::string's operator+ (GCC bug 105651).
set(TEXGRAPH_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND TEXGRAPH_WARNINGS -Wno-restrict)  # a GCC-only flag: clang would warn about it
endif()

add_subdirectory(framework)
add_subdirectory(domain)
add_subdirectory(nodes)
add_subdirectory(tools)
if(TEXGRAPH_BUILD_PYTHON)
  add_subdirectory(tools/python)
endif()
if(TARGET texgraph_python)
  add_subdirectory(tools/blender)  # the Blender add-on, a zip around the Python module
endif()
add_subdirectory(tools/examples)
# Install rules, CMake package and pkg-config file (find_package(texgraph CONFIG) -> texgraph::texgraph).
include(TexgraphInstall)

if(TEXGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
