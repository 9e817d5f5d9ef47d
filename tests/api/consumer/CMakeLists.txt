# A tiny application built against an installed texgraph, with nothing from texgraph's build tree:
# configured with -DCMAKE_PREFIX_PATH=<install prefix> only (tests/api/install_test.cmake does this).
cmake_minimum_required(VERSION 3.25)
project(texgraph_consumer LANGUAGES CXX)

find_package(texgraph 0.1 CONFIG REQUIRED)
message(STATUS "texgraph ${texgraph_VERSION} from ${texgraph_DIR}")

# Through the CMake package.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE texgraph::texgraph)
target_compile_definitions(consumer PRIVATE CONSUMER_GRAPHS_DIR="${texgraph_GRAPHS_DIR}")

# Through pkg-config (FindPkgConfig searches CMAKE_PREFIX_PATH/lib/pkgconfig).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEXGRAPH_PC REQUIRED IMPORTED_TARGET texgraph)
pkg_get_variable(TEXGRAPH_PC_GRAPHS texgraph graphsdir)
add_executable(consumer_pkgconfig main.cpp)
target_link_libraries(consumer_pkgconfig PRIVATE PkgConfig::TEXGRAPH_PC)
target_compile_definitions(consumer_pkgconfig PRIVATE CONSUMER_GRAPHS_DIR="${TEXGRAPH_PC_GRAPHS}")

# Every installed header compiles on its own with only the package's interface (nlohmann-json, glm).
# (texgraph.h is main.cpp's first include.)
file(GLOB headers RELATIVE ${texgraph_INCLUDE_DIR} ${texgraph_INCLUDE_DIR}/texgraph/*.h
  ${texgraph_INCLUDE_DIR}/texgraph/domain/*.h)
list(REMOVE_ITEM headers texgraph/texgraph.h)
set(header_tus "")
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/standalone/${id}.cpp)
  file(WRITE ${tu} "#include <${h}>\n")
  list(APPEND header_tus ${tu})
endforeach()
add_library(standalone_headers OBJECT ${header_tus})
target_link_libraries(standalone_headers PRIVATE texgraph::texgraph)
target_compile_options(standalone_headers PRIVATE -Wall -Wextra -Wpedantic)
