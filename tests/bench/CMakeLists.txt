# Benchmarks (Google Benchmark). Each area adds its own in tests/bench/<area>.cmake.
find_package(benchmark REQUIRED)
file(GLOB bench_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${bench_parts})
  include(${part})
endforeach()
