#pragma once
// glTF animation channels, read by us rather than through Assimp.
//
// Why: Assimp 5.2's glTF2 importer turns every sampler into plain aiVectorKey/aiQuatKey lists with
// no interpolation mode (aiNodeAnim has no such field in 5.2). For InterpolationTest that means
// "Step Scale", "Linear Scale" and "CubicSpline Scale" arrive as identical key lists (consumers then
// interpolate all three linearly), and for CUBICSPLINE samplers only the middle element of each
// (in-tangent, value, out-tangent) triplet survives, so the tangents are lost. Morph weight
// animations do arrive (as aiMeshMorphAnim), but with the same loss. So for .gltf/.glb we keep
// Assimp's meshes, hierarchy, skins and morph targets and replace its animation channels with ours:
// accessors decoded straight from the buffers (float or normalized integer outputs, strides, sparse
// accessors, data: URIs, external .bin, the GLB BIN chunk), interpolation kept as in the file.
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

enum class GltfPath { Translation, Rotation, Scale, Weights };

struct GltfChannel {
  int node = -1;  // glTF node index
  GltfPath path = GltfPath::Translation;
  std::string animation;  // name of the animation it came from
  Track track;
};

struct GltfDocument {
  std::vector<std::string> node_names;  // as Assimp names them: the glTF name, or "nodes[i]" if unnamed
  std::vector<std::vector<int>> node_children;
  std::vector<int> node_mesh;    // the mesh each node carries, -1 for none
  std::vector<int> scene_roots;  // root nodes of the default scene
  std::vector<GltfChannel> channels;
  std::vector<std::string> external_files;  // buffers referenced by URI (for cache keys)
  // Meshes as the file lists them: name ("meshes[i]" if unnamed) and each primitive's material name
  // ("materials[i]" if unnamed, "" for none). Assimp makes one mesh per primitive, but orders the
  // meshes as the scene first reaches them, not as the file lists them.
  std::vector<std::string> mesh_names;
  std::vector<std::vector<std::string>> primitive_materials;
};

// Checks that every buffer view and accessor lies inside its data (Assimp does not, and reads past its
// buffers when they do not). Throws SceneError(Source, ...) naming the view or accessor.
void check_gltf_layout(const std::filesystem::path& file);
// Reads the node tree and every animation channel. Throws SceneError(Source, ...) on malformed data.
GltfDocument read_gltf_document(const std::filesystem::path& file);

// The external buffer files a .gltf references, resolved against its folder (what its geometry and
// animation depend on besides the .gltf itself).
std::vector<std::filesystem::path> gltf_external_files(const std::filesystem::path& file);

// Per glTF node, the scene node Assimp made from it (-1 when none is found): matched by walking both
// trees, checking names, then by name where a name is unique on both sides.
std::vector<int> match_gltf_nodes(const GltfDocument& doc, const Scene& scene);

// Puts the channels on the nodes Assimp made from the same file (matched by walking both trees,
// checking names), replacing whatever animation the scene had. When two animations drive the same
// node property, the first animation in the file wins.
void apply_gltf_animations(const GltfDocument& doc, Scene& scene);

// Standard base64 (RFC 4648); whitespace ignored. Throws std::runtime_error on bad input.
std::vector<unsigned char> decode_base64(std::string_view text);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
