# Image family: the image half of the pipeline (thesis 3.3-3.4). Pure kernels in <family>.h/.cpp, one
# node type per node_*.cpp (thin adapters over the kernels).
set(IMAGE_KERNELS
  edge.cpp
  srgb.cpp
  histogram.cpp
  histogram_shard.cpp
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
  resample.cpp
  scratch_pattern.cpp
  texel_density.cpp
  contact_depth.cpp
  material_presets.cpp
  builtin_textures.cpp
  png_writer.cpp
  image_io.cpp
)
set(IMAGE_NODES
  node_histogram.cpp
  node_histogram_common.cpp
  node_histogram_partial.cpp
  node_histogram_merge.cpp
  node_filter_box.cpp
  node_filter_gaussian.cpp
  node_colormap.cpp
  node_composite_over.cpp
  node_bump.cpp
  node_normal.cpp
  node_roughness.cpp
  node_dilate.cpp
  node_uv_mask.cpp
  node_pattern_scratches.cpp
  node_image_read.cpp
  node_image_write.cpp
)
# zlib: the parallel PNG encoder (png_writer.cpp); a dependency of OpenImageIO anyway.
find_package(ZLIB REQUIRED)
texgraph_node_family(image SOURCES ${IMAGE_KERNELS} ${IMAGE_NODES}
  LIBS OpenImageIO::OpenImageIO TBB::tbb ZLIB::ZLIB)
