# Proximity benchmarks (nodes/proximity): query throughput, the thesis' case, texel mode.
add_executable(bench_proximity proximity_main.cpp proximity_queries.cpp proximity_pendulum.cpp)
target_link_libraries(bench_proximity PRIVATE texgraph_framework texgraph_domain texgraph_nodes_proximity embree benchmark::benchmark
                                              TBB::tbb)
target_include_directories(bench_proximity PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${PROJECT_SOURCE_DIR}/tests/proximity)
target_compile_options(bench_proximity PRIVATE ${TEXGRAPH_WARNINGS})
