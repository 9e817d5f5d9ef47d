# Scene family: the first stage of the pipeline (thesis 3.2): scenes in, the scratcher's sampled
# points and the scratchee's surface out. Pure code in small files; node_*.cpp are thin adapters.
texgraph_node_family(scene SOURCES
  scene_model.cpp
  animation_eval.cpp
  skinning.cpp
  noise.cpp
  primitives.cpp
  builtin_pendulum.cpp
  builtin_robot.cpp
  gltf_animation.cpp
  collada_check.cpp
  assimp_import.cpp
  obj_sequence.cpp
  scene_load.cpp
  host_scene.cpp
  name_match.cpp
  part_select.cpp
  surface_sampling.cpp
  uv_flatten.cpp
  uv_pack.cpp
  uv_generate.cpp
  uv_layout_cache.cpp
  lazy_samples.cpp
  node_scene_load.cpp
  node_animation_sample.cpp
  scene_info.cpp
  node_scene_info.cpp
  LIBS assimp::assimp TBB::tbb)

# CGAL (header-only here) and Eigen only for the chart flattener: CGAL's compile flags stay off the rest.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.1 REQUIRED NO_MODULE)
set_source_files_properties(uv_flatten.cpp PROPERTIES COMPILE_DEFINITIONS "CGAL_EIGEN3_ENABLED")
target_include_directories(texgraph_nodes_scene SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIRS})
