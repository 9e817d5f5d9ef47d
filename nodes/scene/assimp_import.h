#pragma once
// Scene files through Assimp: .gltf/.glb, .fbx, .dae, .obj. Meshes with all their UV sets and
// normals, the node hierarchy, skins (bones, inverse bind matrices, weights), morph targets, and
// node animation channels. For glTF the channels come from our own reader (gltf_animation.h)
// because Assimp 5.2 loses their interpolation modes and cubic tangents.
#include <filesystem>
#include <memory>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct ImportOptions {
  double fps = 0;  // > 0 overrides the file's frame rate; 0: the file's, or 24 if it has none
};

// Throws SceneError(Source, ...) for a missing/unreadable file, an unsupported extension or
// anything Assimp rejects; SceneError(Source, ...) also for NaN/infinite transforms or vertices.
std::shared_ptr<Scene> import_scene_file(const std::filesystem::path& file, const ImportOptions& options);

// Lower-case extensions import_scene_file accepts (".gltf", ...).
const std::vector<std::string>& supported_scene_extensions();

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
