// pattern.scratches: procedural scratch imagery (bare-metal strokes) and its height map.
#include <memory>

#include "image/node_common.h"
#include "image/scratch_pattern.h"

namespace texgraph::imaging::nodes {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

NodeSpec spec() {
  ScratchParams d;
  NodeSpec s;
  s.type = "pattern.scratches";
  s.version = 1;
  s.doc =
      "Seeded thin strokes of bare metal: an RGBA colour image (alpha = stroke coverage, so a base texture "
      "shows between strokes when composite.over blends it) and a height map (1 = intact, grooves lower) for "
      "the bump. Sizes are in UV units, so the look does not depend on the resolution; the images tile. With "
      "a "
      "'direction' input (histogram's direction output) strokes turn to follow the local sliding direction.";
  s.inputs = {{"direction", "image",
               "axial direction map (histogram 'direction'); tile 1001 or the first is used", false}};
  s.outputs = {{"image", "image", "RGBA scratches (colour, straight alpha)"},
               {"height", "image", "1 channel (data)"}};
  s.params = {
      {"resolution", ParamType::IntPair, json::array({1024, 1024}), "[width, height]", 1.0, 65536.0},
      {"seed", ParamType::Int, 1, "random seed", 0.0, {}},
      {"density", ParamType::Float, d.density, "strokes per unit UV area", 0.0, 1e7},
      {"length", ParamType::Float, d.length, "mean stroke length, UV units (strokes vary 0.4x to 1.6x)", 1e-5,
       10.0},
      {"width", ParamType::Float, d.width_uv, "mean stroke width, UV units (strokes vary 0.5x to 1.5x)", 1e-6,
       1.0},
      {"depth", ParamType::Float, d.depth, "groove depth in the height map (strokes vary 0.4x to 1x)", 0.0,
       1.0},
      {"profile",
       ParamType::Enum,
       "v",
       "groove cross-section: v, u (rounded) or flat",
       {},
       {},
       {"v", "u", "flat"}},
      {"curvature", ParamType::Float, d.curvature, "largest turn along a stroke, radians", 0.0, 10.0},
      {"angle", ParamType::Float, 0.0, "mean stroke direction, degrees from +U towards +V", -360.0, 360.0},
      {"spread", ParamType::Float, 180.0,
       "stroke directions spread over angle +- spread/2 degrees (180: any)", 0.0, 360.0},
      {"follow", ParamType::Float, d.follow, "0..1: how strongly strokes turn towards the direction map", 0.0,
       1.0},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  ScratchParams sp;
  std::tie(sp.width, sp.height) = resolution_param(ctx, "resolution", 5);
  sp.seed = uint64_t(p.get_int("seed"));
  sp.density = p.get_float("density");
  sp.length = p.get_float("length");
  sp.width_uv = p.get_float("width");
  sp.depth = p.get_float("depth");
  const std::string prof = p.get_string("profile");
  sp.profile = prof == "u" ? ScratchProfile::U : prof == "flat" ? ScratchProfile::Flat : ScratchProfile::V;
  sp.curvature = p.get_float("curvature");
  sp.angle = p.get_float("angle") * kDeg;
  sp.spread = p.get_float("spread") * kDeg;
  sp.follow = p.get_float("follow");
  auto dir = image_input(ctx, "direction", false);
  const ImageBuffer* db = nullptr;
  if (dir) {
    db = find_tile(*dir, 1001);
    if (!db) db = &dir->tiles[0].buffer;
    if (db->channels < 2)
      throw NodeError("direction", "needs a 2-channel direction map (histogram's 'direction')");
  }
  ScratchImages r = blame("density", [&] { return scratch_pattern(sp, db); });
  ctx.set_output("image", std::make_shared<Image>(std::move(r.color), ImageRole::Color));
  ctx.set_output("height", std::make_shared<Image>(std::move(r.height), ImageRole::Data));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace texgraph::imaging::nodes
