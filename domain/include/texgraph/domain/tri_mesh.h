#pragma once
// A triangle mesh with its UV sets, as the scene family hands it on (the scratchee's surface in
// Samples) and proximity and the glTF writers read it.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex (may be empty: use geometric normals)
  std::vector<std::vector<glm::vec2>>
      uv_sets;  // per vertex, V up (OpenGL convention; glTF V is flipped at import)
  std::vector<std::string> uv_set_names;
  int texture_uv_set = -1;  // the UV set the material's base colour texture uses, -1 if unknown
  std::vector<glm::uvec3> triangles;
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
