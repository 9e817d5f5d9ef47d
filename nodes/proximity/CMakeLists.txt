texgraph_node_family(proximity
  SOURCES
    triangle_bvh.cpp
    uv_islands.cpp
    scratchee_model.cpp
    time_chunks.cpp
    contact_extract.cpp
    node_proximity_filter.cpp
  LIBS embree TBB::tbb)
