# Bounded-memory benchmarks: texel mode and surface sampling streamed into histograms (time and peak
# RSS, each memory figure from a fresh child process of the same binary), against the materialized path.
add_executable(bench_memory memory_bench.cpp)
target_link_libraries(bench_memory PRIVATE texgraph_framework texgraph_domain texgraph_nodes_util texgraph_nodes_analysis texgraph_nodes_proximity texgraph_nodes_image texgraph_nodes_export
                                           texgraph_nodes_scene embree benchmark::benchmark TBB::tbb)
target_include_directories(bench_memory PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${PROJECT_SOURCE_DIR}/tests/proximity
                                                ${PROJECT_SOURCE_DIR}/tests/files)
target_compile_options(bench_memory PRIVATE ${TEXGRAPH_WARNINGS})
