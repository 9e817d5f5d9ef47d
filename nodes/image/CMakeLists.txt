# Image family: the image half of the pipeline (thesis 3.3-3.4). Pure kernels in <family>.h/.cpp, one
# node type per node_*.cpp (thin adapters over the kernels).
set(IMAGE_KERNELS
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
  scratch_surface.cpp
  texel_density.cpp
  contact_depth.cpp
  material_presets.cpp
  builtin_textures.cpp
  png_writer.cpp
  png_memo.cpp
  exr_file.cpp
  file_readers.cpp
  oiio_module.cpp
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
# zlib: the parallel PNG encoder (png_writer.cpp). OpenEXR: EXR files (exr_file.cpp). OpenImageIO is
# not linked: it costs every process ~0.3 s of start-up, so the formats and kernels that need it live in
# the texgraph_oiio module below, loaded with dlopen on first use (oiio_module.cpp).
find_package(ZLIB REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)
texgraph_node_family(image SOURCES ${IMAGE_KERNELS} ${IMAGE_NODES}
  LIBS TBB::tbb ZLIB::ZLIB PNG::PNG OpenEXR::OpenEXR ${CMAKE_DL_LIBS})

# The OpenImageIO module: beside libtexgraph in texgraph/ (build tree: nodes/texgraph/, install:
# lib/texgraph/); it links no texgraph code (oiio_module_api.h).
add_library(texgraph_oiio MODULE oiio_module_impl.cpp)
target_link_libraries(texgraph_oiio PRIVATE OpenImageIO::OpenImageIO)
target_include_directories(texgraph_oiio PRIVATE ${PROJECT_SOURCE_DIR}/nodes ${PROJECT_SOURCE_DIR}/framework/include)
target_compile_options(texgraph_oiio PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(texgraph_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/nodes/texgraph)
set_source_files_properties(oiio_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXGRAPH_OIIO_MODULE_NAME=\"libtexgraph_oiio.so\";TEXGRAPH_OIIO_MODULE_BUILD_PATH=\"${PROJECT_BINARY_DIR}/nodes/texgraph/libtexgraph_oiio.so\"")
# Whatever links the image nodes can load the module, so building them builds it.
add_dependencies(texgraph_nodes_image texgraph_oiio)
install(TARGETS texgraph_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/texgraph)
