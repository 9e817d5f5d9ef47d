# The glTF writer: unit tests on its pieces, round trips through Assimp, and the independent consumers
# (the Khronos glTF-Validator through Node, Blender's glTF importer) on the files graphrun writes.
texgraph_add_test(test_export
  SOURCES export_unit_test.cpp roundtrip_test.cpp consumers_test.cpp uv_layout_test.cpp
  LIBS texgraph_nodes_util texgraph_nodes_scene texgraph_nodes_proximity texgraph_nodes_image
       texgraph_nodes_analysis texgraph_nodes_export OpenImageIO::OpenImageIO)
add_dependencies(test_export graphrun)
target_compile_definitions(test_export PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")
