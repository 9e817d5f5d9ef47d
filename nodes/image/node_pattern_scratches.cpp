// pattern.scratches: procedural scratch imagery (bare-metal strokes) and its height map.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "image/box_filter.h"
#include "image/contact_depth.h"
#include "image/image_io.h"
#include "image/material_presets.h"
#include "image/node_common.h"
#include "image/over.h"
#include "image/resample.h"
#include "image/scratch_pattern.h"
#include "image/scratch_surface.h"
#include "image/texel_density.h"
#include "texgraph/builtin_source.h"
#include "texgraph/domain/length_units.h"
#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Lengths in UV units, or with a unit in the world (true).
constexpr Choice<bool> kWorldUnits[] = {{"uv", false}, {"world", true}};

NodeSpec spec() {
  const ScratchParams d;
  return {
      .type = "pattern.scratches",
      .version = 4,  // 4: strokes laid out on the surface, across UV seams
      .doc =
          "Seeded thin strokes of bare metal: an RGBA colour image (alpha = stroke coverage, so a base "
          "texture shows between strokes when composite.over blends it) and a height map (1 = intact, "
          "grooves lower) for the bump. Sizes are in UV units, so the look does not depend on the "
          "resolution; the images tile. With a 'direction' input (histogram's direction output) strokes turn "
          "to follow the local sliding direction and end where it has turned more than max_turn from their "
          "start (a reversal of the motion: no hooks). With a 'mask' (the heat map) strokes follow the wear: "
          "a stroke starts with probability = the wear there, is deeper, wider and longer where the wear is "
          "higher, and ends where the contact track ends (wear 0). 'source' = a file uses that image instead "
          "(resampled to 'resolution', kept only where the mask has wear), with height = 1 - depth * its "
          "alpha. units = world (with 'samples', and 'layout' when the maps were made in a layout of "
          "proximity's) sizes strokes in the scene: length, width and spacing are lengths in scene units or "
          "with a unit (\"2mm\"), density is per square scene unit, each UV island gets strokes of the same "
          "world size and as many per world area whatever its texel density, and strokes are laid out on the "
          "surface: one that reaches a UV seam goes on in the neighbouring island from the same point of the "
          "shared edge (edges found by shared positions). With 'contact_depth' and "
          "'contact_count' (histograms of the same contacts weighted by depth and by count) the grooves are "
          "as deep and wide as the scratcher pressed in, the start probability still follows the wear.",
      .inputs =
          {{.name = "direction",
            .type = "image",
            .doc = "axial direction map (histogram 'direction'); tile 1001 or the first is used",
            .required = false},
           {.name = "size_of",
            .type = "image",
            .doc = "optional: the outputs take this image's size (its first tile), drawn at 'resolution' and "
                   "resampled (the base texture, so the albedo, height and normal maps share its size)",
            .required = false},
           {.name = "mask",
            .type = "image",
            .doc = "wear: the heat map (its red read as the thesis' blend reads it) or 1 channel in [0, 1]; "
                   "tile 1001 or the first is used",
            .required = false},
           {.name = "samples",
            .type = "samples",
            .doc = "units = world: the scratchee (pair 0's) whose world size the strokes take",
            .required = false},
           {.name = "layout",
            .type = "uvlayout",
            .doc = "units = world: the UV layout the maps were made in (proximity's 'layout'); without it "
                   "the scratchee's own UV set",
            .required = false},
           {.name = "contact_depth",
            .type = "image",
            .doc = "histogram of the contacts weighted by depth (tile 1001)",
            .required = false},
           {.name = "contact_count",
            .type = "image",
            .doc = "histogram of the same contacts' counts (tile 1001)",
            .required = false}},
      .outputs = {{.name = "image", .type = "image", .doc = "RGBA scratches (colour, straight alpha)"},
                  {.name = "height", .type = "image", .doc = "1 channel (data)"}},
      .params =
          {{.name = "source",
            .type = ParamType::InputPath,
            .default_value = "builtin:procedural",
            .doc = "builtin:procedural (strokes drawn here) or a file of scratch imagery",
            .is_pattern = is_udim_pattern},
           auto_resolution_spec("[width, height] the strokes are drawn at; \"auto\": the size of 'size_of' "
                                "(1024x1024 when it is not connected)"),
           {.name = "seed", .type = ParamType::Int, .default_value = 1, .doc = "random seed", .min = 0.0},
           {.name = "density",
            .type = ParamType::Float,
            .default_value = d.density,
            .doc = "strokes per unit UV area (units = world: per square scene unit)",
            .min = 0.0,
            .max = 1e7},
           {.name = "units",
            .type = ParamType::Enum,
            .default_value = "uv",
            .doc = "uv: length, width and density in UV units; world: in the scene's units (needs 'samples')",
            .choices = choice_names(kWorldUnits)},
           {.name = "length",
            .type = ParamType::Json,
            .default_value = d.length,
            .doc = "mean stroke length (strokes vary 0.4x to 1.6x): UV units, or with units = world scene "
                   "units or a length with a unit (\"5mm\")"},
           {.name = "width",
            .type = ParamType::Json,
            .default_value = d.width_uv,
            .doc = "mean stroke width (strokes vary 0.5x to 1.5x), in the units of 'length'"},
           {.name = "spacing",
            .type = ParamType::Json,
            .default_value = 0.0,
            .doc = "units = world: mean distance between stroke starts (a length as for 'length'): density = "
                   "1 / spacing^2; 0 uses 'density'"},
           {.name = "depth",
            .type = ParamType::Float,
            .default_value = d.depth,
            .doc = "groove depth in the height map (strokes vary 0.4x to 1x)",
            .min = 0.0,
            .max = 1.0},
           {.name = "profile",
            .type = ParamType::Enum,
            .default_value = "v",
            .doc = "groove cross-section: v, u (rounded) or flat",
            .choices = choice_names(kScratchProfiles)},
           {.name = "curvature",
            .type = ParamType::Float,
            .default_value = d.curvature,
            .doc = "largest turn along a stroke, radians",
            .min = 0.0,
            .max = 10.0},
           {.name = "angle",
            .type = ParamType::Float,
            .default_value = 0.0,
            .doc = "mean stroke direction, degrees from +U towards +V",
            .min = -360.0,
            .max = 360.0},
           {.name = "spread",
            .type = ParamType::Float,
            .default_value = 180.0,
            .doc = "stroke directions spread over angle +- spread/2 degrees (180: any)",
            .min = 0.0,
            .max = 360.0},
           {.name = "follow",
            .type = ParamType::Float,
            .default_value = d.follow,
            .doc = "0..1: how strongly strokes turn towards the direction map",
            .min = 0.0,
            .max = 1.0},
           {.name = "material",
            .type = ParamType::Enum,
            .default_value = "custom",
            .doc = "custom (the params as given) or a preset whose exposed colour, groove profile and "
                   "hardness replace profile and scratchee_hardness",
            .choices = material_choices()},
           {.name = "scratcher_hardness",
            .type = ParamType::Float,
            .default_value = 6.0,
            .doc = "Mohs hardness of the scratcher (6: hardened steel): a harder scratcher cuts more, deeper "
                   "scratches",
            .min = 0.0,
            .max = 10.0},
           {.name = "scratchee_hardness",
            .type = ParamType::Float,
            .default_value = 3.0,
            .doc =
                "Mohs hardness of the scratched surface (3: a paint film); strokes start with probability "
                "and cut to depth times clamp((scratcher - scratchee) / 3, 0.05, 1.5), the first capped at 1",
            .min = 0.0,
            .max = 10.0},
           {.name = "max_turn",
            .type = ParamType::Float,
            .default_value = 45.0,
            .doc = "degrees: with follow = 1, a stroke ends where the direction map has turned more than "
                   "this from the stroke's start (no hooks where the motion reverses)",
            .min = 0.0,
            .max = 180.0}},
      .check_params =
          [](const ParamView& p) {
            check_auto_resolution(p);
            const bool world = p.get_enum("units", kWorldUnits);
            for (const char* name : {"length", "width", "spacing"}) {
              const ParamValue& v = p.raw(name);
              if (!world && !v.is_number())
                throw NodeError(name, "with units = uv expected a number (UV units), got " + v.dump());
              const Length l = parse_length(v, name);
              if (std::string(name) != "spacing" && !(l.value > 0)) throw NodeError(name, "must be > 0");
            }
          },
  };
}

// A file of scratch imagery at the pattern's size as RGBA, kept only where the mask has wear; its alpha is
// the groove.
ScratchImages file_imagery(const std::string& path, const ScratchParams& sp, const WearMask& wear) {
  Image img;
  try {
    ReadOptions o;
    o.role = RoleChoice::Color;
    img = read_image_file(path, o);
  } catch (const std::exception& e) {
    throw NodeError("source", e.what());
  }
  ImageBuffer b = img.first();
  if (b.width != sp.width || b.height != sp.height) b = resize(b, sp.width, sp.height);
  ScratchImages out{ImageBuffer(sp.width, sp.height, 4), ImageBuffer(sp.width, sp.height, 1)};
  const int C = b.channels;
  const bool has_alpha = C == 2 || C == 4;
  for (int y = 0; y < sp.height; ++y)
    for (int x = 0; x < sp.width; ++x) {
      float a = has_alpha ? b.at(x, y, C - 1) : 1.f;
      if (wear.image) {
        const ImageBuffer& m = *wear.image;
        const int mx = std::min(m.width - 1, x * m.width / sp.width);
        const int my = std::min(m.height - 1, y * m.height / sp.height);
        if (!(scratch_alpha(
                  m.pixels.data() + (size_t(my) * size_t(m.width) + size_t(mx)) * size_t(m.channels),
                  m.channels, wear.is_color, 0.f) > 0.f))
          a = 0.f;
      }
      for (int c = 0; c < 3; ++c) out.color.at(x, y, c) = b.at(x, y, C >= 3 ? c : 0);
      out.color.at(x, y, 3) = a;
      out.height.at(x, y) = 1.f - float(sp.depth) * a;
    }
  return out;
}

// The scratchee's surface in the world and at the pattern's size, at the first sampled time (its size
// then: a rigid part's transform scales it).
ScratchSurface scratchee_surface(const ComputeContext& ctx, const Samples& samples, int W, int H) {
  const TriMesh& mesh = samples.scratchee_mesh(0);
  std::vector<glm::vec3> positions;
  if (samples.scratchee_rigid(0)) {
    const glm::dmat4 m = samples.scratchee_transform(0, 0);
    positions.reserve(mesh.positions.size());
    for (const glm::vec3& v : mesh.positions)
      positions.push_back(glm::vec3(m * glm::dvec4(glm::dvec3(v), 1.0)));
  } else {
    samples.scratchee_world_positions(0, 0, positions);
  }
  std::shared_ptr<const UvLayout> layout = ctx.input_as<UvLayout>("layout");
  if (!layout) {
    const int set = samples.scratchee_uv_set(0);
    if (set < 0 || size_t(set) >= mesh.uv_sets.size())
      throw NodeError("layout", "units = world: the scratchee has no UV set; connect proximity's 'layout'");
    auto own = std::make_shared<UvLayout>();
    own->uv = mesh.uv_sets[size_t(set)];
    own->triangles = mesh.triangles;
    layout = own;  // one island per triangle: each triangle's own scale
  }
  return blame("layout", [&] { return make_scratch_surface(positions, mesh.triangles, *layout, W, H); });
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  ScratchParams sp;
  const auto like = image_input(ctx, "size_of", false);
  std::tie(sp.width, sp.height) = auto_resolution_param(ctx, 5, like.get(), kDefaultMapSize);
  // Strokes are drawn at 'resolution' and then averaged down or up to size_of's size: thin strokes on a
  // small base texture keep their share of each texel instead of vanishing between texel centres.
  int out_w = sp.width, out_h = sp.height;
  if (like && !like->tiles.empty()) {
    out_w = like->tiles[0].buffer.width;
    out_h = like->tiles[0].buffer.height;
  }
  {
    // The working set before drawing: colour (4) and height (1) at 'resolution', the world-scale map (1)
    // with units = world, and the same five channels again at size_of's size when they are resampled.
    const bool world_units = p.get_string("units") == "world";
    const double drawn = double(sp.width) * double(sp.height) * (5 + (world_units ? 1 : 0));
    const bool resampled = out_w != sp.width || out_h != sp.height;
    const double bytes = (drawn + (resampled ? double(out_w) * double(out_h) * 5 : 0.0)) * sizeof(float);
    ctx.check_memory(
        "resolution", bytes,
        fmt::format("strokes drawn at 'resolution' {}x{} ({} floats a texel: colour, height{}){}", sp.width,
                    sp.height, world_units ? 6 : 5, world_units ? ", world scale" : "",
                    resampled
                        ? fmt::format(" and resampled to size_of's {}x{} (5 floats a texel)", out_w, out_h)
                        : std::string()),
        "'resolution'");
  }
  auto to_output_size = [&](ImageBuffer b) {
    return b.width == out_w && b.height == out_h ? b : resize(b, out_w, out_h);
  };
  sp.seed = uint64_t(p.get_int("seed"));
  sp.density = p.get_float("density");
  const bool world = p.get_enum("units", kWorldUnits);
  std::shared_ptr<const Samples> samples;
  if (world) {
    samples = ctx.input_as<Samples>("samples");
    if (!samples || samples->pair_count() == 0)
      throw NodeError("units", "units = world needs the 'samples' input (the scratchee's size)");
  }
  const double metres = samples ? samples->metres_per_unit() : 0.0;
  auto length_param = [&](const char* name) {
    return to_scene_units(parse_length(p.raw(name), name), metres, name);
  };
  sp.length = length_param("length");
  sp.width_uv = length_param("width");
  if (world && length_param("spacing") > 0) {
    const double spacing = length_param("spacing");
    sp.density = 1.0 / (spacing * spacing);
  }
  sp.depth = p.get_float("depth");
  sp.profile = p.get_enum("profile", kScratchProfiles);
  sp.curvature = p.get_float("curvature");
  sp.angle = p.get_float("angle") * kDeg;
  sp.spread = p.get_float("spread") * kDeg;
  sp.follow = p.get_float("follow");
  sp.max_turn = p.get_float("max_turn") * kDeg;
  double scratchee = p.get_float("scratchee_hardness");
  if (const MaterialPreset* m = material_param(p)) {
    for (int c = 0; c < 3; ++c) sp.metal[size_t(c)] = m->exposed[size_t(c)];
    sp.profile = m->profile;
    scratchee = m->hardness;
  }
  sp.severity = scratch_severity(p.get_float("scratcher_hardness"), scratchee);
  auto dir = image_input(ctx, "direction", false);
  const ImageBuffer* db = nullptr;
  if (dir) {
    db = find_tile(*dir, 1001);
    if (!db) db = &dir->tiles[0].buffer;
    if (db->channels < 2)
      throw NodeError("direction", "needs a 2-channel direction map (histogram's 'direction')");
  }
  auto mask = image_input(ctx, "mask", false);
  WearMask wear;
  if (mask) {
    wear.image = find_tile(*mask, 1001);
    if (!wear.image) wear.image = &mask->tiles[0].buffer;
    wear.is_color = mask->role == ImageRole::Color;
  }
  ScratchSurface surface;
  if (world) {
    surface = scratchee_surface(ctx, *samples, sp.width, sp.height);
    sp.surface = &surface;
  }
  ImageBuffer depth;
  const auto depth_sum = image_input(ctx, "contact_depth", false);
  const auto depth_count = image_input(ctx, "contact_count", false);
  if (bool(depth_sum) != bool(depth_count))
    throw NodeError(
        depth_sum ? "contact_count" : "contact_depth",
        "contact_depth and contact_count go together (histograms weighted by depth and by count)");
  if (depth_sum) {
    const ImageBuffer* d = find_tile(*depth_sum, 1001);
    const ImageBuffer* n = find_tile(*depth_count, 1001);
    if (!d || !n) throw NodeError("contact_depth", "the depth and count histograms need tile 1001");
    // The same neighbourhood the direction map is averaged over (1% of the size).
    const int r = std::max(1, int(std::lround(0.01 * std::max(d->width, d->height))));
    depth = blame("contact_depth", [&] { return contact_depth_map(*d, *n, r); });
    sp.contact_depth = &depth;
  }
  const std::string source = p.get_path("source");
  if (!(is_builtin(source) && builtin_name(source) == "procedural")) {
    ScratchImages f = file_imagery(source, sp, wear);
    ctx.set_output("image", std::make_shared<Image>(to_output_size(std::move(f.color)), ImageRole::Color));
    ctx.set_output("height", std::make_shared<Image>(to_output_size(std::move(f.height)), ImageRole::Data));
    return;
  }
  ScratchImages r = blame("density", [&] { return scratch_pattern(sp, db, 0, wear); });
  ctx.set_output("image", std::make_shared<Image>(to_output_size(std::move(r.color)), ImageRole::Color));
  ctx.set_output("height", std::make_shared<Image>(to_output_size(std::move(r.height)), ImageRole::Data));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
