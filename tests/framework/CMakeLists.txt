# Framework tests (issue 2): validation, scheduler, cache, graphrun, deep graphs. The graphrun tests
# run the real binary, found through TEXGRAPH_GRAPHRUN.
texgraph_add_test(framework_tests
  SOURCES support.cpp validation_test.cpp scheduler_test.cpp cache_test.cpp graphrun_test.cpp
          robustness_test.cpp deep_graph_test.cpp huge_page_allocator_test.cpp warnings_test.cpp
          enum_param_test.cpp atomic_file_test.cpp
  LIBS texgraph_nodes_util)
target_compile_definitions(framework_tests PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")
add_dependencies(framework_tests graphrun)
