texgraph_node_family(proximity
  SOURCES
    triangle_bvh.cpp
    query_order.cpp
    uv_islands.cpp
    scratchee_model.cpp
    time_chunks.cpp
    contact_memo.cpp
    contact_extract.cpp
    contact_warnings.cpp
    texel_raster.cpp
    candidate_scan.cpp
    texel_bake.cpp
    node_proximity_common.cpp
    node_proximity_filter.cpp
    node_proximity_texels.cpp
  LIBS embree TBB::tbb)
# closest_on_pack's lanes must round exactly as closest_on_prepared: no fused multiply-adds anywhere.
target_compile_options(texgraph_nodes_proximity PRIVATE -ffp-contract=off)
