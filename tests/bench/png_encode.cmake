# bench_png_encode: the PNG encoder's level, filter and strategy, speed against size on real maps.
add_executable(bench_png_encode ${CMAKE_CURRENT_LIST_DIR}/png_encode.cpp)
target_link_libraries(bench_png_encode PRIVATE texgraph_framework texgraph_domain texgraph_nodes_image TBB::tbb)
target_include_directories(bench_png_encode PRIVATE ${PROJECT_SOURCE_DIR}/nodes)
target_compile_options(bench_png_encode PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(bench_png_encode PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
