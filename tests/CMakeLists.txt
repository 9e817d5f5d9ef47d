find_package(GTest REQUIRED)
include(GoogleTest)

# texgraph_add_test(NAME SOURCES a.cpp b.cpp LIBS texgraph_nodes_image ...)
# Links the framework objects and the listed node families directly, so one family's tests build
# without the others.
function(texgraph_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE texgraph_framework texgraph_domain ${T_LIBS} GTest::gtest GTest::gtest_main TBB::tbb)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${TEXGRAPH_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TEXGRAPH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    TEXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(area framework scene proximity image analysis e2e api reliability fuzz files readers export report blender shard)
  add_subdirectory(${area})
endforeach()

if(TEXGRAPH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
