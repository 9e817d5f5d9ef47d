#pragma once
// The scratchee alone, in its place, with the UV layout the maps were made in as TEXCOORD_0, so the
// maps can be applied in any program that reads glTF: a part without UVs of its own gets the generated
// layout this way. The base colour map, when given, is on its material (baseColorTexture), so a viewer
// shows the maps on the part straight away.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

struct UvLayoutMesh {
  std::string name;
  glm::dmat4 matrix{1.0};  // the node's transform (mesh space to world)
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex or empty
  std::vector<glm::vec2> uvs;      // per vertex, V up (texgraph's convention; written flipped for glTF)
  std::vector<glm::uvec3> triangles;
  std::string uv_name;                      // the layout's name ("generated" or the file's set), in extras
  const ImageBuffer* base_color = nullptr;  // optional: linear light, written as an sRGB PNG
};

// The binary glTF. Throws std::invalid_argument on inconsistent sizes or indices out of range.
std::string uv_layout_glb(const UvLayoutMesh& mesh, const std::string& generator);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
