texgraph_add_test(image_tests
  SOURCES
    test_srgb.cpp
    test_histogram.cpp
    test_histogram_shard.cpp
    test_box_filter.cpp
    test_gaussian.cpp
    test_island_map.cpp
    test_colormap.cpp
    test_over.cpp
    test_bump_normal.cpp
    test_dilate.cpp
    test_scratch_pattern.cpp
    test_scratch_world.cpp
    test_png_writer.cpp
    test_image_io.cpp
    test_nodes.cpp
  LIBS texgraph_nodes_image OpenImageIO::OpenImageIO)
