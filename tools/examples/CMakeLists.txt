# Examples of embedding texgraph. They use only the public headers and libtexgraph, as an
# application built against the installed package would; they are installed as documentation.
add_executable(texgraph_example_embed embed_scratch_map.cpp)
target_link_libraries(texgraph_example_embed PRIVATE texgraph)
target_compile_options(texgraph_example_embed PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(texgraph_example_embed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(FILES embed_scratch_map.cpp example.py DESTINATION ${CMAKE_INSTALL_DATADIR}/texgraph/examples)
