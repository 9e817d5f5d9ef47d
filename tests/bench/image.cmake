# bench_image: the image half of the pipeline at 4K/8K, kernel by kernel and as a chain, with OpenImageIO
# baselines in the same run. tools/bench/image_vs_oiiotool.sh compares the chain with oiiotool.
add_executable(bench_image ${CMAKE_CURRENT_LIST_DIR}/image_chain.cpp ${CMAKE_CURRENT_LIST_DIR}/image_bench_data.cpp)
target_link_libraries(bench_image PRIVATE texgraph_framework texgraph_domain texgraph_nodes_image OpenImageIO::OpenImageIO benchmark::benchmark TBB::tbb)
target_include_directories(bench_image PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${CMAKE_CURRENT_LIST_DIR})
target_compile_options(bench_image PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(bench_image PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
