#pragma once
// graphrun --info SCENE: what a scene has (objects, meshes, materials, primitives, joints, UV sets,
// bounds, animation range and rate, declared unit), through a two-node graph scene.load -> scene.info.
#include <string>

namespace graphrun {

// Prints the scene's contents (as JSON when `as_json`) and returns the exit code.
int print_scene_info(const std::string& scene, bool as_json);

}  // namespace graphrun
