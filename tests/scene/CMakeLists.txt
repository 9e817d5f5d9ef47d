texgraph_add_test(scene_tests
  SOURCES
    test_animation_eval.cpp
    test_name_match.cpp
    test_gltf_conformance.cpp
    test_import_formats.cpp
    test_pendulum.cpp
    test_lazy_samples.cpp
    test_robot.cpp
    test_errors.cpp
    test_nodes.cpp
    test_node_errors.cpp
  LIBS texgraph_nodes_scene assimp::assimp)

texgraph_add_test(uv_generate_tests
  SOURCES test_uv_generate.cpp
  LIBS texgraph_nodes_scene TBB::tbb)

# Developer tool: top-down PNG of the built-in pendulum's contacts (brute force), for eyeballing.
add_executable(scene_preview scene_preview.cpp)
target_link_libraries(scene_preview PRIVATE texgraph_framework texgraph_domain texgraph_nodes_scene OpenImageIO::OpenImageIO TBB::tbb)
target_compile_options(scene_preview PRIVATE ${TEXGRAPH_WARNINGS})

# Developer tool: PNG of a generated UV layout (charts and outlines), alone or over a map, for eyeballing.
add_executable(uv_layout_preview uv_layout_preview.cpp)
target_link_libraries(uv_layout_preview PRIVATE texgraph_framework texgraph_domain texgraph_nodes_scene OpenImageIO::OpenImageIO TBB::tbb)
target_include_directories(uv_layout_preview PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(uv_layout_preview PRIVATE ${TEXGRAPH_WARNINGS})
