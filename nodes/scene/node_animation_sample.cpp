// animation.sample: which objects scratch which, over which frames, sampled where (thin adapter
// over lazy_samples.h). Its value is lazy: points are computed when proximity.filter asks.
#include "scene/lazy_samples.h"
#include "scene/node_errors.h"
#include "scene/part_select.h"
#include "texgraph/node.h"
#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

scene::SampleSettings settings_from(const ParamView& p);

NodeSpec spec() {
  return {
      .type = "animation.sample",
      // 3: generated UV layouts; 4: part selectors, frames "auto", surface spacing from the threshold;
      // 5: skyline packing of generated layouts; 6: a value per scratchee when there are several
      .version = 6,
      .doc =
          "Samples the animation: the scratcher's points in world space (and their velocities) at each "
          "sampled time, and the scratchee's surface at that time. Parts are picked by selectors: a node "
          "name or glob (Maya namespaces ignored), material:NAME, mesh:NAME, primitive:MESH/INDEX or "
          "joint:NAME (the triangles skinned mostly to that joint), each with globs; a name spelled exactly "
          "as in the scene matches only itself. Every scratcher is paired with every scratchee unless "
          "'pairs' lists them. With several scratchees the output is a set of samples, one per scratchee "
          "(its pairs only): every node downstream runs once per scratchee and writes its files into a "
          "folder named after it. Times are frame / fps for frames first..last (inclusive; default the "
          "animation's own range) with 'substeps' samples per frame. Points are the scratcher's distinct "
          "vertices (the thesis) or points spread uniformly over its surface ('surface': spaced at 'spacing' "
          "x 'threshold' when a threshold is given, else 'density' per square unit; deterministic for "
          "'seed'). Velocities are central differences over 1 ms carried through the transform/skin/morph "
          "chain.",
      .inputs = {{.name = "scene", .type = "scene", .doc = "the scene"}},
      .outputs = {{.name = "samples",
                   .type = "samples",
                   .doc = "lazy samples: points per pair and time, computed on demand"}},
      .params =
          {{.name = "scratcher",
            .type = ParamType::StringList,
            .default_value = "arm",
            .doc = "scratcher part(s): node names or globs, material:, mesh:, primitive:, joint: selectors"},
           {.name = "scratchee",
            .type = ParamType::StringList,
            .default_value = "plate",
            .doc = "scratchee part(s), selectors as for scratcher"},
           {.name = "pairs",
            .type = ParamType::StringList,
            .default_value = ParamValue::array(),
            .doc = "explicit pairs 'SCRATCHER>SCRATCHEE' (selectors); when given, scratcher and scratchee "
                   "are ignored"},
           {.name = "frames",
            .type = ParamType::Json,
            .default_value = "auto",
            .doc = "[first, last] frame, inclusive, in the scene's frame numbering; \"auto\": the "
                   "animation's own range"},
           {.name = "substeps",
            .type = ParamType::Int,
            .default_value = 1,
            .doc = "samples per frame",
            .min = 1.0,
            .max = 100000.0},
           {.name = "fps",
            .type = ParamType::Float,
            .default_value = 0.0,
            .doc = "frames per second for time = frame / fps; 0 = the scene's",
            .min = 0.0},
           {.name = "sampling",
            .type = ParamType::Enum,
            .default_value = "vertices",
            .doc = "where on the scratcher: 'vertices' (every distinct vertex, the thesis) or 'surface' "
                   "(uniform)",
            .choices = choice_names(scene::kSamplingModes)},
           {.name = "density",
            .type = ParamType::Float,
            .default_value = 16.0,
            .doc = "surface sampling: points per square scene unit (world area at the first sampled frame)",
            .min = 0.0},
           {.name = "threshold",
            .type = ParamType::Json,
            .default_value = 0.0,
            .doc =
                "surface sampling: the proximity threshold the points serve (scene units, or a length such "
                "as \"2mm\"); when not 0, points are spaced at 'spacing' x threshold instead of 'density'"},
           {.name = "spacing",
            .type = ParamType::Float,
            .default_value = 0.0625,
            .doc = "surface sampling with a threshold: point spacing as a fraction of it",
            .min = 1e-6},
           {.name = "seed",
            .type = ParamType::Int,
            .default_value = 0,
            .doc = "surface sampling: seed of the point layout",
            .min = 0.0},
           {.name = "uv_set",
            .type = ParamType::String,
            .default_value = "auto",
            .doc = "scratchee UV set: \"auto\" (the set its material's base colour texture uses; else the "
                   "first; a generated layout, with a warning, when it has none), \"generate\" (an automatic "
                   "layout: charts cut at sharp edges, flattened conformally, packed at one texel density), "
                   "an index (\"0\" = first) or a name"}},
      // Rebuilding the tables from the (disk-cached) scene takes milliseconds; a disk copy would
      // duplicate the scene. The value still serializes, should the policy change.
      .cache = CachePolicy::Memory,
      // A reversed frame range is a graph error (exit 2), found before the scene is loaded.
      .check_params =
          [](const ParamView& p) {
            const scene::SampleSettings s = settings_from(p);
            scene::map_scene_errors([&] { scene::check_settings(s); });
          },
      // A dry run resolves the selectors against the scene: a part that is not there is a graph error.
      .dry_run_check =
          [](ComputeContext& ctx) {
            auto scene = ctx.input_as<scene::Scene>("scene");
            if (!scene) return;
            const scene::SampleSettings s = settings_from(ctx.params());
            scene::map_scene_errors([&] { scene::check_selectors(*scene, s); });
          },
  };
}

scene::SampleSettings settings_from(const ParamView& p) {
  scene::SampleSettings s;
  s.scratcher = p.get_strings("scratcher");
  s.scratchee = p.get_strings("scratchee");
  s.pairs = p.get_strings("pairs");
  const ParamValue& frames = p.raw("frames");
  if (frames.is_string() && frames.get<std::string>() == "auto") {
    s.frames_auto = true;
  } else if (frames.is_array() && frames.size() == 2 && frames[0].is_number_integer() &&
             frames[1].is_number_integer()) {
    s.first_frame = frames[0].get<int64_t>(), s.last_frame = frames[1].get<int64_t>();
  } else {
    throw NodeError("frames", "expected [first, last] (two integers) or \"auto\", got " + frames.dump());
  }
  s.substeps = p.get_int("substeps");
  s.fps = p.get_float("fps");
  s.sampling = p.get_enum("sampling", scene::kSamplingModes);
  s.density = p.get_float("density");
  const ParamValue& threshold = p.raw("threshold");
  if (!(threshold.is_number() && threshold.get<double>() == 0))
    s.threshold = parse_length(threshold, "threshold");
  s.spacing = p.get_float("spacing");
  s.seed = uint64_t(p.get_int("seed"));
  s.uv_set = p.get_string("uv_set");
  return s;
}

void compute(ComputeContext& ctx) {
  auto scene = ctx.input_as<scene::Scene>("scene");
  if (!scene) throw NodeError("the 'scene' input is not a scene value");
  const scene::SampleSettings settings = settings_from(ctx.params());
  auto samples = scene::map_scene_errors([&] { return scene::LazySamples::create(scene, settings); });
  for (const std::string& w : samples->warnings()) ctx.warn(w);
  auto per_scratchee = scene::LazySamples::by_scratchee(samples);
  if (per_scratchee.size() == 1) {
    ctx.set_output("samples", std::move(samples));
    return;
  }
  // Several scratchees: a texture set each; everything downstream runs once per scratchee.
  std::vector<std::string> names, short_names;
  for (const auto& one : per_scratchee) {
    names.push_back(one->pair(0).scratchee);
    short_names.push_back(scene::part_short_name(names.back()));
  }
  const auto folders = part_folders(short_names);
  auto set = std::make_shared<PartSet>();
  for (size_t k = 0; k < per_scratchee.size(); ++k)
    set->parts.push_back({names[k], folders[k], per_scratchee[k]});
  ctx.set_output("samples", std::move(set));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
