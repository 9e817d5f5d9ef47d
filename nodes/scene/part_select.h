#pragma once
// Parts of a scene that animation.sample pairs up: what a selector string picks.
//
//   NAME or GLOB          nodes with geometry by name (one part per node), Maya namespaces ignored
//   material:NAME         every triangle whose material is NAME (one part per material)
//   mesh:NAME             every primitive of the file's mesh NAME (one part per mesh)
//   primitive:MESH/INDEX  primitive INDEX of mesh MESH (INDEX may be a glob too: primitive:body/*)
//   joint:NAME            the triangles skinned mostly to joint NAME (their summed vertex weights are
//                         largest for it), plus meshes the joint's node carries itself
//
// NAME may be a glob (* ? [...]); a name spelled exactly as in the scene matches only itself, so
// "nodes[1]" is the node of that name, not a character class.
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/domain/scene_error.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Some triangles of one mesh placed by one node (all of them when `all`).
struct PartPiece {
  uint32_t node = 0, mesh = 0;
  bool all = true;
  std::vector<uint32_t> triangles;  // indices into the mesh's triangles when !all, ascending
};

struct ScenePart {
  std::string name;  // the node name for node selectors, "material:NAME" etc. for the others
  std::vector<PartPiece> pieces;
  size_t triangle_count(const Scene& scene) const;
};

enum class SelectorKind { Node, Material, Mesh, Primitive, Joint };
SelectorKind selector_kind(const std::string& selector);

// A part's name without its selector kind: "material:Pad" -> "Pad", "primitive:body/3" -> "body/3";
// a node's name as it is.
std::string part_short_name(const std::string& part_name);

// The parts one selector picks, in scene order. Throws SceneError(input, ...) when it picks nothing,
// listing what the scene has for that selector kind.
std::vector<ScenePart> select_parts(const Scene& scene, const std::string& selector, SceneInput input);
// Every selector's parts, each part once (by name), in the order given.
std::vector<ScenePart> select_parts(const Scene& scene, const std::vector<std::string>& selectors,
                                    SceneInput input);

// What the scene offers per selector kind (for --info and messages): names in scene order, each once.
std::vector<std::string> material_names(const Scene& scene);
std::vector<std::string> mesh_names(const Scene& scene);
std::vector<std::string> primitive_names(const Scene& scene);  // "MESH/INDEX"
std::vector<std::string> joint_names(const Scene& scene);

// Per triangle of a skinned mesh, the scene node of the joint it is skinned mostly to (-1 when the
// mesh is not skinned).
std::vector<int32_t> dominant_joints(const Scene& scene, uint32_t mesh);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
