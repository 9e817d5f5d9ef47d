# Embedding tests. They link the shared libtexgraph only and include only <texgraph/...> headers,
# as a host application does (not texgraph_add_test, which links the framework objects directly).
add_executable(api_tests api_eval_test.cpp api_host_node_test.cpp api_cancel_test.cpp api_errors_test.cpp
  api_log_test.cpp host_nodes.cpp)
target_link_libraries(api_tests PRIVATE texgraph GTest::gtest GTest::gtest_main)
target_compile_options(api_tests PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(api_tests PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")
add_dependencies(api_tests graphrun)
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS api)
