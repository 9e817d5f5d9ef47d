#pragma once
// A texgraph scene as glTF: the node hierarchy with rest transforms, every mesh (positions, normals, UV
// sets, skins, morph targets), and the keyframed channels as one animation, keys copied as they are
// (STEP, LINEAR and CUBICSPLINE keep their interpolation). Parts that received maps get their own
// material and, as TEXCOORD_0, the UVs the maps were made in.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "export/gltf_builder.h"
#include "scene/part_select.h"
#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

// UVs per triangle corner over all of a node's meshes in the node's order (as animation.sample joins
// them): corner c of the node's triangle t reads uv[triangles[t][c]]. V up, as inside texgraph.
struct CornerUvs {
  std::vector<glm::vec2> uv;
  std::vector<glm::uvec3> triangles;
};

struct TexturedPart {
  // The part's name: a scene node's, or a selector part's ("material:NAME", ...) whose `pieces` say
  // which triangles it takes.
  std::string node;
  // UVs of the part's triangles: the pieces' triangles in order, or the node's meshes' as CornerUvs says.
  CornerUvs uvs;
  int material = -1;      // index in the builder
  bool tangents = false;  // write TANGENT (the material has a normal map)
  // Material of each variant in SceneExportOptions::variants (KHR_materials_variants), same order.
  std::vector<int> variant_materials;
  // The triangles of a selector part (scene/part_select.h); empty: every mesh of the node `node`. Where
  // a piece takes only some of a mesh's triangles, the mesh is written as two primitives: the part's
  // triangles with the part's material and the rest with the default one, sharing skin and morphs.
  std::vector<scene::PartPiece> pieces;
};

struct SceneExportOptions {
  bool animation = true;
  int default_material = -1;  // for every other mesh (-1: glTF's default material)
  std::string animation_name = "animation";
  // Names of switchable looks (KHR_materials_variants, which model-viewer and Blender offer as a choice).
  std::vector<std::string> variants;
};

// glTF UV (origin at the top-left of the image, V down) of a texgraph UV (V up).
inline glm::vec2 gltf_uv(glm::vec2 uv) { return {uv.x, 1.f - uv.y}; }

// Adds scene 0 with the whole scene. Throws std::invalid_argument when a part is not in the scene, its
// UVs do not cover its triangles, or it has not one material per variant.
void add_scene(Builder& builder, const scene::Scene& scene, const std::vector<TexturedPart>& parts,
               const SceneExportOptions& options);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
