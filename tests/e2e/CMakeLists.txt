# End-to-end behaviour the thesis reports, on the shipped default graph, through the public API.
texgraph_add_test(test_e2e SOURCES pendulum_behaviour_test.cpp determinism_test.cpp texel_graph_test.cpp
  LIBS texgraph_nodes_util texgraph_nodes_scene texgraph_nodes_proximity texgraph_nodes_image texgraph_nodes_analysis texgraph_nodes_export)
add_dependencies(test_e2e graphrun)
target_compile_definitions(test_e2e PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")
