// animation.sample: which objects scratch which, over which frames, sampled where (thin adapter
// over lazy_samples.h). Its value is lazy: points are computed when proximity.filter asks.
#include "scene/lazy_samples.h"
#include "scene/part_select.h"
#include "texgraph/node.h"
#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

scene::SampleSettings settings_from(const ParamView& p);

NodeSpec spec() {
  NodeSpec s;
  s.type = "animation.sample";
  // 3: generated UV layouts; 4: part selectors, frames "auto", surface spacing from the threshold;
  // 5: skyline packing of generated layouts; 6: a value per scratchee when there are several
  s.version = 6;
  s.doc =
      "Samples the animation: the scratcher's points in world space (and their velocities) at each sampled "
      "time, and the scratchee's surface at that time. Parts are picked by selectors: a node name or glob "
      "(Maya namespaces ignored), material:NAME, mesh:NAME, primitive:MESH/INDEX or joint:NAME (the "
      "triangles skinned mostly to that joint), each with globs; a name spelled exactly as in the scene "
      "matches only itself. Every scratcher is paired with every scratchee unless 'pairs' lists them. "
      "With several scratchees the output is a set of samples, one per scratchee (its pairs only): every "
      "node downstream runs once per scratchee and writes its files into a folder named after it. "
      "Times are frame / fps for frames first..last (inclusive; default the animation's own range) with "
      "'substeps' samples per frame. Points are the scratcher's distinct vertices (the thesis) or points "
      "spread uniformly over its surface ('surface': spaced at 'spacing' x 'threshold' when a threshold is "
      "given, else 'density' per square unit; deterministic for 'seed'). "
      "Velocities are central differences over 1 ms carried through the transform/skin/morph chain.";
  s.inputs = {{"scene", "scene", "the scene"}};
  s.outputs = {{"samples", "samples", "lazy samples: points per pair and time, computed on demand"}};
  ParamSpec scratcher{
      "scratcher", ParamType::StringList, "arm",
      "scratcher part(s): node names or globs, material:, mesh:, primitive:, joint: selectors"};
  ParamSpec scratchee{"scratchee", ParamType::StringList, "plate",
                      "scratchee part(s), selectors as for scratcher"};
  ParamSpec pairs{"pairs", ParamType::StringList, json::array(),
                  "explicit pairs 'SCRATCHER>SCRATCHEE' (selectors); when given, scratcher and "
                  "scratchee are ignored"};
  ParamSpec frames{
      "frames", ParamType::Json, "auto",
      "[first, last] frame, inclusive, in the scene's frame numbering; \"auto\": the animation's "
      "own range"};
  ParamSpec substeps{"substeps", ParamType::Int, 1, "samples per frame"};
  substeps.min = 1;
  substeps.max = 100000;
  ParamSpec fps{"fps", ParamType::Float, 0.0, "frames per second for time = frame / fps; 0 = the scene's"};
  fps.min = 0;
  ParamSpec sampling{
      "sampling", ParamType::Enum, "vertices",
      "where on the scratcher: 'vertices' (every distinct vertex, the thesis) or 'surface' (uniform)"};
  sampling.choices = {"vertices", "surface"};
  ParamSpec density{"density", ParamType::Float, 16.0,
                    "surface sampling: points per square scene unit (world area at the first sampled frame)"};
  density.min = 0;
  ParamSpec threshold{"threshold", ParamType::Json, 0.0,
                      "surface sampling: the proximity threshold the points serve (scene units, or a length "
                      "such as \"2mm\"); when not 0, points are spaced at 'spacing' x threshold instead of "
                      "'density'"};
  ParamSpec spacing{"spacing", ParamType::Float, 0.0625,
                    "surface sampling with a threshold: point spacing as a fraction of it"};
  spacing.min = 1e-6;
  ParamSpec seed{"seed", ParamType::Int, 0, "surface sampling: seed of the point layout"};
  seed.min = 0;
  ParamSpec uv{
      "uv_set", ParamType::String, "auto",
      "scratchee UV set: \"auto\" (the set its material's base colour texture uses; else the first; a "
      "generated layout, with a warning, when it has none), \"generate\" (an automatic layout: charts cut at "
      "sharp edges, flattened conformally, packed at one texel density), an index (\"0\" = first) or a name"};
  s.params = {scratcher, scratchee, pairs,     frames,  substeps, fps,
              sampling,  density,   threshold, spacing, seed,     uv};
  // Rebuilding the tables from the (disk-cached) scene takes milliseconds; a disk copy would
  // duplicate the scene. The value still serializes, should the policy change.
  s.cache = CachePolicy::Memory;
  // A reversed frame range is a graph error (exit 2), found before the scene is loaded.
  s.check_params = [](const ParamView& p) { scene::check_settings(settings_from(p)); };
  // A dry run resolves the selectors against the scene: a part that is not there is a graph error.
  s.dry_run_check = [](ComputeContext& ctx) {
    auto scene = ctx.input_as<scene::Scene>("scene");
    if (scene) scene::check_selectors(*scene, settings_from(ctx.params()));
  };
  return s;
}

scene::SampleSettings settings_from(const ParamView& p) {
  scene::SampleSettings s;
  s.scratcher = p.get_strings("scratcher");
  s.scratchee = p.get_strings("scratchee");
  s.pairs = p.get_strings("pairs");
  const json& frames = p.raw("frames");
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
  s.sampling =
      p.get_string("sampling") == "surface" ? scene::SamplingMode::Surface : scene::SamplingMode::Vertices;
  s.density = p.get_float("density");
  const json& threshold = p.raw("threshold");
  if (!(threshold.is_number() && threshold.get<double>() == 0))
    s.threshold = scene::parse_length(threshold, "threshold");
  s.spacing = p.get_float("spacing");
  s.seed = uint64_t(p.get_int("seed"));
  s.uv_set = p.get_string("uv_set");
  return s;
}

void compute(ComputeContext& ctx) {
  auto scene = ctx.input_as<scene::Scene>("scene");
  if (!scene) throw NodeError("the 'scene' input is not a scene value");
  auto samples = scene::LazySamples::create(scene, settings_from(ctx.params()));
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
