# Scene benchmarks (nodes/scene): sampling throughput and memory of animation.sample's lazy samples.
add_executable(bench_scene scene_sampling.cpp)
target_link_libraries(bench_scene PRIVATE texgraph_framework texgraph_domain texgraph_nodes_scene benchmark::benchmark TBB::tbb)
target_include_directories(bench_scene PRIVATE ${PROJECT_SOURCE_DIR}/nodes)
target_compile_options(bench_scene PRIVATE ${TEXGRAPH_WARNINGS})
