# Image family: the image half of the pipeline (thesis 3.3-3.4). Pure kernels in <family>.h/.cpp, one
# node type per node_*.cpp (thin adapters over the kernels).
set(IMAGE_KERNELS
  edge.cpp
  srgb.cpp
  histogram.cpp
  island_map.cpp
  box_filter.cpp
  gaussian_filter.cpp
  colormaps_data.cpp
  colormap.cpp
  over.cpp
  luminance_contrast.cpp
  normal_map.cpp
  material_maps.cpp
  dilate.cpp
)
set(IMAGE_NODES
)
texgraph_node_family(image SOURCES ${IMAGE_KERNELS} ${IMAGE_NODES}
  LIBS OpenImageIO::OpenImageIO TBB::tbb)
