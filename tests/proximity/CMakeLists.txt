texgraph_add_test(proximity_tests
  SOURCES
    closest_point_test.cpp
    closest_point_pack_test.cpp
    candidate_scan_test.cpp
    query_order_test.cpp
    contact_math_test.cpp
    triangle_bvh_test.cpp
    uv_islands_test.cpp
    filter_exactness_test.cpp
    filter_behaviour_test.cpp
    texel_test.cpp
    node_test.cpp
    mergeable_test.cpp
    contact_memo_test.cpp
  LIBS texgraph_nodes_proximity texgraph_nodes_image embree)
