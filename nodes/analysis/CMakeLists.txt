texgraph_node_family(analysis SOURCES
  hotspots.cpp
  node_report_hotspots.cpp
  node_json_write.cpp
  LIBS TBB::tbb
)
