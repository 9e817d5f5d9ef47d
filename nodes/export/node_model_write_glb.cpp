// model.write_glb: the scene as a binary glTF with the maps on the scratchee (thin adapter over
// scene_export.h and pbr_material.h).
#include <memory>

#include "export/gltf_builder.h"
#include "export/pbr_material.h"
#include "export/scene_export.h"
#include "scene/part_select.h"
#include "scene/scene_model.h"
#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/image.h"
#include "texgraph/node.h"
#include "texgraph/output_file.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  return {
      .type = "model.write_glb",
      .version = 2,
      .doc =
          "Writes the scene as a binary glTF (.glb) that any glTF viewer plays: the node hierarchy, every "
          "mesh (with skins and morph targets), the keyframed animation as it is in the scene (STEP, LINEAR "
          "and CUBICSPLINE keys kept), and on the scratchee a metallic-roughness material carrying the maps: "
          "base_color as baseColorTexture (sRGB), normal as normalTexture, and occlusion, roughness and "
          "metallic packed into one texture's R, G and B (glTF's occlusionTexture and "
          "metallicRoughnessTexture). The scratchee's TEXCOORD_0 is the UV layout the maps were made in "
          "('layout' from proximity.filter or proximity.texels, else the samples' UV set), flipped to glTF's "
          "convention (UV 0,0 at the image's top-left). A scratchee picked by a selector (material:, "
          "primitive:, joint:, mesh:) takes only its own triangles: a mesh it shares is split into the "
          "scratchee's triangles and the rest, with the same skin and morph targets. Other meshes and "
          "triangles get a plain grey material and their own UV sets. Written atomically.",
      .inputs =
          {{.name = "scene", .type = "scene", .doc = "the scene to write"},
           {.name = "samples",
            .type = "samples",
            .doc = "which part is the scratchee (pair 0's), and its UVs when 'layout' is absent"},
           {.name = "layout",
            .type = "uvlayout",
            .doc = "the UV layout the maps were made in (proximity's 'layout')",
            .required = false},
           {.name = "base_color", .type = "image", .doc = "base colour map (albedo)", .required = false},
           {.name = "normal",
            .type = "image",
            .doc = "tangent-space normal map, OpenGL convention (+Y up the image)",
            .required = false},
           {.name = "occlusion",
            .type = "image",
            .doc = "ambient occlusion map (channel 0)",
            .required = false},
           {.name = "roughness", .type = "image", .doc = "roughness map (channel 0)", .required = false},
           {.name = "metallic", .type = "image", .doc = "metallic map (channel 0)", .required = false},
           {.name = "heatmap",
            .type = "image",
            .doc = "a second look for the scratchee (the heat map over the base, say): with it, the file has "
                   "two material variants, 'albedo' (the maps) and 'heatmap' (this image as base colour), "
                   "switchable in viewers that support KHR_materials_variants",
            .required = false}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = "model.glb",
                  .doc = "file to write, relative to --out"},
                 {.name = "animation",
                  .type = ParamType::Bool,
                  .default_value = true,
                  .doc = "write the scene's animation"},
                 {.name = "roughness",
                  .type = ParamType::Float,
                  .default_value = 0.5,
                  .doc = "the scratchee's roughness where no roughness map is connected",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "metallic",
                  .type = ParamType::Float,
                  .default_value = 0.0,
                  .doc = "the scratchee's metallic where no metallic map is connected",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "normal_scale",
                  .type = ParamType::Float,
                  .default_value = 1.0,
                  .doc = "glTF normalTexture.scale: strength of the normal map",
                  .min = 0.0}},
      .writes_files = true,
  };
}

const ImageBuffer* map_input(const ComputeContext& ctx, const char* port) {
  ValuePtr v = ctx.input(port);
  if (!v) return nullptr;
  auto img = std::dynamic_pointer_cast<const Image>(v);
  if (!img || img->tiles.empty()) throw NodeError(port, std::string("input '") + port + "' is not an image");
  return &img->first();
}

// The parts the samples' scratchee selector picks: the selector comes with the samples, so a part it
// does not find is the samples' fault.
std::vector<scene::ScenePart> select_scratchee(const scene::Scene& scene, const std::string& selector) {
  return map_kernel_errors<SceneInput>(
      [](SceneInput) { return "samples"; },
      [&] { return scene::select_parts(scene, selector, SceneInput::Scratchee); });
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto scene = ctx.input_as<scene::Scene>("scene");
  if (!scene) throw NodeError("scene", "the 'scene' input is not a scene");
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples || samples->pair_count() == 0) throw NodeError("samples", "the 'samples' input has no pairs");

  gltf::TexturedPart part;
  part.node = samples->pair(0).scratchee;
  for (size_t k = 1; k < samples->pair_count(); ++k)
    if (samples->pair(k).scratchee != part.node) {
      ctx.warn("the maps go on '" + part.node + "' (pair 0's scratchee) only; '" +
               samples->pair(k).scratchee + "' keeps the plain material");
      break;
    }
  // A selector part is some triangles of some meshes, in the order the samples join them.
  if (scene::selector_kind(part.node) != scene::SelectorKind::Node)
    for (scene::ScenePart& sp : select_scratchee(*scene, part.node))
      if (sp.name == part.node) part.pieces = std::move(sp.pieces);
  if (auto layout = ctx.input_as<UvLayout>("layout")) {
    part.uvs.uv = layout->uv;
    part.uvs.triangles = layout->triangles;
  } else {
    const TriMesh& mesh = samples->scratchee_mesh(0);
    part.uvs.uv = mesh.uv_sets.at(size_t(samples->scratchee_uv_set(0)));
    part.uvs.triangles = mesh.triangles;
  }

  gltf::Builder b(std::string("texgraph ") + version());
  gltf::MaterialMaps maps;
  maps.base_color = map_input(ctx, "base_color");
  maps.normal = map_input(ctx, "normal");
  maps.occlusion = map_input(ctx, "occlusion");
  maps.roughness = map_input(ctx, "roughness");
  maps.metallic = map_input(ctx, "metallic");
  maps.roughness_value = float(p.get_float("roughness"));
  maps.metallic_value = float(p.get_float("metallic"));
  maps.normal_scale = float(p.get_float("normal_scale"));
  if (auto base = ctx.input_as<Image>("base_color"); base && base->role == ImageRole::Data)
    throw NodeError("base_color", "expects a colour image (linear light), got a data image");
  try {
    part.material = gltf::add_pbr_material(b, maps, part.node + "_wear");
    part.tangents = maps.normal != nullptr;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();  // "<map> map is WxH, ..." names the map that differs
    throw NodeError(what.substr(0, what.find(' ')), what);
  }
  gltf::SceneExportOptions options;
  if (const ImageBuffer* heat = map_input(ctx, "heatmap")) {
    gltf::MaterialMaps look;
    look.base_color = heat;
    look.roughness_value = 0.6f;
    options.variants = {"albedo", "heatmap"};
    part.variant_materials = {part.material, gltf::add_pbr_material(b, look, part.node + "_heatmap")};
  }
  options.animation = p.get_bool("animation");
  options.default_material = gltf::add_plain_material(b, "default", 0.6f, 0.5f, 0.0f);
  try {
    gltf::add_scene(b, *scene, {part}, options);
  } catch (const std::invalid_argument& e) {
    throw NodeError(ctx.input("layout") ? "layout" : "samples", e.what());
  }
  ctx.check_cancelled();
  write_output_file(ctx, "path", [&] { return b.glb(); });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
