# Automatic UV layout (nodes/scene/uv_generate.h): layout time at 10k, 100k and 1M triangles.
add_executable(bench_uv_layout uv_layout.cpp)
target_link_libraries(bench_uv_layout PRIVATE texgraph_framework texgraph_domain texgraph_nodes_scene benchmark::benchmark TBB::tbb)
target_include_directories(bench_uv_layout PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${PROJECT_SOURCE_DIR}/tests/scene)
target_compile_options(bench_uv_layout PRIVATE ${TEXGRAPH_WARNINGS})
