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

NodeSpec spec() {
  return {
      .type = "roughness.from_mask",
      .version = 2,
      .doc =
          "PBR maps that line up with composite.over's scratch blend: the scratch coverage is the alpha that "
          "blend gives the scratches (min(mask red + padding, 1), 0 where the heat map is empty, times the "
          "scratch image's own alpha if 'scratches' is connected). roughness = base + (scratched - base) * "
          "coverage, and likewise metallic: where scratches expose bare metal the surface becomes metallic.",
      .inputs = {{.name = "mask", .type = "image", .doc = "the heat map (or any mask; channel 0 is red)"},
                 {.name = "scratches",
                  .type = "image",
                  .doc = "the scratch image whose alpha shapes the strokes",
                  .required = false}},
      .outputs = {{.name = "roughness", .type = "image", .doc = "1 channel (data)"},
                  {.name = "metallic", .type = "image", .doc = "1 channel (data)"}},
      .params = {{.name = "padding",
                  .type = ParamType::Float,
                  .default_value = 0.2,
                  .doc = "as composite.over's padding",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "base",
                  .type = ParamType::Float,
                  .default_value = 0.55,
                  .doc = "roughness of the intact (painted) surface",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "scratched",
                  .type = ParamType::Float,
                  .default_value = 0.3,
                  .doc = "roughness of scratched bare metal",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "metallic_base",
                  .type = ParamType::Float,
                  .default_value = 0.0,
                  .doc = "metallic of the intact surface",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "metallic_scratched",
                  .type = ParamType::Float,
                  .default_value = 1.0,
                  .doc = "metallic of scratched bare metal",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "material",
                  .type = ParamType::Enum,
                  .default_value = "custom",
                  .doc = "custom (the four values as given) or a preset whose roughness and metallic of the "
                         "intact and the scratched surface replace them",
                  .choices = material_choices()}},
  };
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
  if (const MaterialPreset* m = material_param(p)) v = *m;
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
