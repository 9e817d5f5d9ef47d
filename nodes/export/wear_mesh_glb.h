#pragma once
// The scratchee with its per-vertex wear as a .glb: custom float attributes _CONTACTS, _DEPTH and _WEAR
// (glTF's application-specific attributes, names starting with an underscore) and COLOR_0 holding heat
// colours, which every glTF viewer shows.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "export/vertex_wear.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

struct WearMesh {
  std::string name;
  glm::dmat4 matrix{1.0};  // the node's transform (mesh space to world)
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex or empty
  std::vector<glm::vec2> uvs;      // per vertex (V up) or empty
  std::vector<glm::uvec3> triangles;
  VertexWear wear;
  std::vector<glm::vec3> colors;  // linear RGB per vertex
};

// The binary glTF. Throws std::invalid_argument on inconsistent sizes.
std::string wear_mesh_glb(const WearMesh& mesh, const std::string& generator);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
