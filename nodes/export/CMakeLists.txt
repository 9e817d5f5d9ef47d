# Export family: scenes and wear out as glTF 2.0 binaries (.glb). Pure writers in small files;
# node_*.cpp are thin adapters.
texgraph_node_family(export SOURCES
  gltf_builder.cpp
  png_bytes.cpp
  pbr_material.cpp
  tangents.cpp
  scene_export.cpp
  vertex_wear.cpp
  wear_mesh_glb.cpp
  uv_layout_glb.cpp
  node_model_write_glb.cpp
  node_wear_write_glb.cpp
  node_uv_layout_write_glb.cpp
  LIBS texgraph_nodes_image texgraph_nodes_scene)
