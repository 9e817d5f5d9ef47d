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
  name_match.cpp
  part_select.cpp
  surface_sampling.cpp
  lazy_samples.cpp
  node_scene_load.cpp
  node_animation_sample.cpp
  scene_info.cpp
  node_scene_info.cpp
  LIBS assimp::assimp TBB::tbb)
