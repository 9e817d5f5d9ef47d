# Scene files written by the tests (glTF text, GLB, OBJ sequences, a PNG base) through the whole chain:
# the public API for UV correctness, the graphrun binary for the shipped default graph.
texgraph_add_test(test_files
  SOURCES uv_chain_test.cpp real_export_test.cpp builtin_robot_cli_test.cpp generated_uv_test.cpp memory_refusal_test.cpp real_assets_test.cpp texture_sets_test.cpp
  LIBS texgraph_nodes_util texgraph_nodes_scene texgraph_nodes_proximity texgraph_nodes_image texgraph_nodes_analysis texgraph_nodes_export
       OpenImageIO::OpenImageIO)
add_dependencies(test_files graphrun)
target_compile_definitions(test_files PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")

# A few seconds: graphrun under prlimit --as with a texel bake the system cannot allocate (exit 3, one line
# naming the node, no std::bad_alloc, nothing written).
add_test(NAME address_limit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/address_limit_test.sh $<TARGET_FILE:graphrun>
  ${PROJECT_SOURCE_DIR})
set_tests_properties(address_limit PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "files;asan_slow")
# OpenImageIO stays unloaded unless a format needs it (start-up; see the script).
add_test(NAME graphrun_lazy_oiio
  COMMAND ${CMAKE_COMMAND} -DGRAPHRUN=$<TARGET_FILE:graphrun> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/lazy_oiio_test -P ${CMAKE_CURRENT_SOURCE_DIR}/lazy_oiio_test.cmake)
set_tests_properties(graphrun_lazy_oiio PROPERTIES TIMEOUT 300 LABELS "files;startup")
