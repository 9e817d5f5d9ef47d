# bench_framework: the runtime's own overhead (issue 2). A 1,000-node chain of math.add: resolve,
# cold evaluation and fully cached evaluation; and a 64 MiB cache entry read from disk against a plain
# read() of a file of the same size, in the same run; first touch of fresh memory on 4 KiB and 2 MiB pages.
add_executable(bench_framework ${CMAKE_CURRENT_LIST_DIR}/framework_main.cpp ${CMAKE_CURRENT_LIST_DIR}/framework_chain.cpp
                               ${CMAKE_CURRENT_LIST_DIR}/framework_disk.cpp ${CMAKE_CURRENT_LIST_DIR}/memory_first_touch.cpp)
target_link_libraries(bench_framework PRIVATE texgraph_framework texgraph_domain texgraph_nodes_util benchmark::benchmark TBB::tbb)
target_compile_options(bench_framework PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(bench_framework PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
