// scene.load: a scene from a file or a built-in demo (thin adapter over scene_load.h).
#include "scene/host_scene.h"
#include "scene/node_errors.h"
#include "scene/obj_sequence.h"
#include "scene/scene_load.h"
#include "texgraph/builtin_source.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  return {
      .type = "scene.load",
      .version = 4,  // 4: glTF mesh and material names matched through the nodes that carry them
      .doc =
          "A scene: a file (.gltf, .glb, .fbx, .dae, .obj, or an OBJ sequence such as arm.####.obj with one "
          "file per frame) read through Assimp, with meshes, UV sets, normals, node hierarchy, keyframed "
          "node animation (glTF STEP/LINEAR/CUBICSPLINE as in the file), skinning and morph targets; or a "
          "built-in demo: builtin:pendulum (the thesis' test set-up: a prism 'arm' swinging over a 'plate', "
          "with noise making its end skip); or host:NAME, meshes per frame that the host application (e.g. "
          "Blender through the Python module) registered. subdivisions, frame_count, noise_amplitude and "
          "seed shape the built-ins and are ignored for files.",
      .outputs = {{.name = "scene", .type = "scene", .doc = "the scene (nodes, meshes, animation)"}},
      .params =
          {{.name = "source",
            .type = ParamType::InputPath,
            .default_value = "builtin:pendulum",
            .doc = "scene file, OBJ sequence pattern ('#' = one digit of the frame number), builtin:NAME or "
                   "host:NAME",
            .is_pattern = scene::is_sequence_pattern},
           {.name = "subdivisions",
            .type = ParamType::Int,
            .default_value = 0,
            .doc = "built-in arm tessellation: 0 = the thesis' 8-vertex prism; s >= 1 = 8 s + 10 vertices "
                   "(27 gives the thesis' 226)",
            .min = 0.0,
            .max = 6'000'000.0},
           {.name = "frame_count",
            .type = ParamType::Int,
            .default_value = 256,
            .doc = "built-ins: length of the animation in frames",
            .min = 1.0,
            .max = 10'000'000.0},
           {.name = "noise_amplitude",
            .type = ParamType::Float,
            .default_value = 30.0,
            .doc =
                "built-ins: peak lift of the noise on the arm's tilt, degrees (0 = a clean arc with no gaps)",
            .min = 0.0,
            .max = 90.0},
           {.name = "seed",
            .type = ParamType::Int,
            .default_value = 0,
            .doc = "built-ins: noise seed",
            .min = 0.0},
           {.name = "fps",
            .type = ParamType::Float,
            .default_value = 0.0,
            .doc = "frames per second; 0 = the file's (FBX states one; glTF and Collada: the rate their key "
                   "times sit on; else 24), built-ins 24",
            .min = 0.0},
           {.name = "unit",
            .type = ParamType::String,
            .default_value = "",
            .doc =
                "length of one scene unit (\"cm\", \"m\", \"in\", ...) when the file declares none or "
                "declares it wrongly; \"\" = the file's (glTF metres, FBX UnitScaleFactor, Collada <unit>)"}},
      .cache = CachePolicy::Disk,
      // An OBJ sequence's frames and a .gltf's external buffers are not the InputPath file itself.
      // A host scene's key is its content.
      .hash_extra =
          [](const ParamView& p) {
            const std::string source = p.get_path("source");
            return is_host_source(source) ? scene::host_scene_fingerprint(source)
                                          : scene::source_fingerprint(source);
          },
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  scene::LoadOptions o;
  o.subdivisions = int(p.get_int("subdivisions"));
  o.frame_count = int(p.get_int("frame_count"));
  o.noise_amplitude_deg = p.get_float("noise_amplitude");
  o.seed = uint64_t(p.get_int("seed"));
  o.fps = p.get_float("fps");
  o.unit = p.get_string("unit");
  ctx.progress(0.0);
  const std::string source = p.get_path("source");
  if (is_host_source(source)) {
    auto host = scene::map_scene_errors([&] { return scene::find_host_scene(source).scene; });
    if (o.fps > 0 && o.fps != host->fps) {  // retime a copy; the host's scene stays as registered
      auto retimed = std::make_shared<scene::Scene>(*host);
      retimed->fps = o.fps;
      retimed->time_begin = retimed->sequence_frames.front() / o.fps;
      retimed->time_end = retimed->sequence_frames.back() / o.fps;
      host = retimed;
    }
    ctx.set_output("scene", host);
    ctx.progress(1.0);
    return;
  }
  ctx.set_output("scene", scene::map_scene_errors([&] { return scene::load_scene(source, o); }));
  ctx.progress(1.0);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
