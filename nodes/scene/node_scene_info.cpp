// scene.info: what a scene has (thin adapter over scene_info.h), as a JSON value; graphrun --info
// prints it.
#include "scene/scene_info.h"
#include "texgraph/json_value.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "scene.info";
  s.doc =
      "What a scene has, to pick parts and settings: objects with their primitives (material, vertex and "
      "triangle counts, UV sets), meshes, materials, joints (with the triangles skinned mostly to each), "
      "bounding boxes in scene units and metres, the animation's time range, frame range and frame rate, "
      "and the unit the file declares. 'text' holds the same as readable lines.";
  s.inputs = {{"scene", "scene", "the scene"}};
  s.outputs = {{"info", "json", "the scene's contents"}};
  s.cache = CachePolicy::Memory;
  return s;
}

void compute(ComputeContext& ctx) {
  auto scene = ctx.input_as<scene::Scene>("scene");
  if (!scene) throw NodeError("the 'scene' input is not a scene value");
  json info = scene::scene_info(*scene);
  info["text"] = scene::scene_info_text(info);
  ctx.set_output("info", std::make_shared<JsonValue>(std::move(info)));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
