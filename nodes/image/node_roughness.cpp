// roughness.from_mask: roughness and metallic maps from the scratch blend (the thesis' future work).
#include <memory>
#include <string>
#include <vector>

#include "image/material_maps.h"
#include "image/material_presets.h"
#include "image/node_common.h"
#include "image/resample.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

std::vector<std::string> material_choices() {
  std::vector<std::string> c = {"custom"};
  for (auto& n : material_preset_names()) c.push_back(n);
  return c;
}

NodeSpec spec() {
  NodeSpec s;
  s.type = "roughness.from_mask";
  s.version = 2;
  s.doc =
      "PBR maps that line up with composite.over's scratch blend: the scratch coverage is the alpha that "
      "blend "
      "gives the scratches (min(mask red + padding, 1), 0 where the heat map is empty, times the scratch "
      "image's own alpha if 'scratches' is connected). roughness = base + (scratched - base) * coverage, and "
      "likewise metallic: where scratches expose bare metal the surface becomes metallic.";
  s.inputs = {{"mask", "image", "the heat map (or any mask; channel 0 is red)"},
              {"scratches", "image", "the scratch image whose alpha shapes the strokes", false}};
  s.outputs = {{"roughness", "image", "1 channel (data)"}, {"metallic", "image", "1 channel (data)"}};
  s.params = {
      {"padding", ParamType::Float, 0.2, "as composite.over's padding", 0.0, 1.0},
      {"base", ParamType::Float, 0.55, "roughness of the intact (painted) surface", 0.0, 1.0},
      {"scratched", ParamType::Float, 0.3, "roughness of scratched bare metal", 0.0, 1.0},
      {"metallic_base", ParamType::Float, 0.0, "metallic of the intact surface", 0.0, 1.0},
      {"metallic_scratched", ParamType::Float, 1.0, "metallic of scratched bare metal", 0.0, 1.0},
      {"material",
       ParamType::Enum,
       "custom",
       "custom (the four values as given) or a preset whose roughness and metallic of the intact and the "
       "scratched surface replace them",
       {},
       {},
       material_choices()},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto mask = image_input(ctx, "mask"), fg = image_input(ctx, "scratches", false);
  MaterialPreset v{"custom",
                   {},
                   float(p.get_float("base")),
                   float(p.get_float("metallic_base")),
                   float(p.get_float("scratched")),
                   float(p.get_float("metallic_scratched")),
                   ScratchProfile::V,
                   0.f};
  if (const MaterialPreset* m = find_material_preset(p.get_string("material"))) v = *m;
  auto rough = std::make_shared<Image>(), metal = std::make_shared<Image>();
  rough->role = metal->role = ImageRole::Data;
  for (const ImageTile& t : mask->tiles) {
    ImageBuffer fgb;
    const ImageBuffer* fp = nullptr;
    if (fg) {
      fp = find_tile(*fg, t.udim);
      if (!fp && fg->tiles.size() == 1) fp = &fg->tiles[0].buffer;
      if (fp && (fp->width != t.buffer.width || fp->height != t.buffer.height)) {
        fgb = resize(*fp, t.buffer.width, t.buffer.height);
        fp = &fgb;
      }
    }
    const ImageBuffer cov = blame("mask", [&] {
      return scratch_coverage(t.buffer, mask->role == ImageRole::Color, float(p.get_float("padding")), fp);
    });
    rough->tiles.push_back({t.udim, lerp_by_coverage(cov, v.base_roughness, v.scratch_roughness)});
    metal->tiles.push_back({t.udim, lerp_by_coverage(cov, v.base_metallic, v.scratch_metallic)});
    ctx.check_cancelled();
  }
  ctx.set_output("roughness", rough);
  ctx.set_output("metallic", metal);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
