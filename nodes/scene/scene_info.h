#pragma once
// What a scene has, for people choosing parts and settings: objects, meshes, materials, primitives,
// joints, UV sets, bounding boxes (scene units and metres), the animation's time range and frame
// rate, the declared unit. As JSON (scene.info's value, the API) and as text (graphrun --info).
#include <string>

#include "scene/scene_model.h"
#include "texgraph/json.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

json scene_info(const Scene& scene);
std::string scene_info_text(const json& info);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
