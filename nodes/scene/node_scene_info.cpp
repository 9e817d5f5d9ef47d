// scene.info: what a scene has (thin adapter over scene_info.h), as a JSON value; graphrun --info
// prints it.
#include "scene/scene_info.h"
#include "texgraph/json_value.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  return {
      .type = "scene.info",
      .doc =
          "What a scene has, to pick parts and settings: objects with their primitives (material, vertex and "
          "triangle counts, UV sets), meshes, materials, joints (with the triangles skinned mostly to each), "
          "bounding boxes in scene units and metres, the animation's time range, frame range and frame rate, "
          "and the unit the file declares. 'text' holds the same as readable lines.",
      .inputs = {{.name = "scene", .type = "scene", .doc = "the scene"}},
      .outputs = {{.name = "info", .type = "json", .doc = "the scene's contents"}},
      .cache = CachePolicy::Memory,
  };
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
