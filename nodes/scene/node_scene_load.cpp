// scene.load: a scene from a file or a built-in demo (thin adapter over scene_load.h).
#include "scene/host_scene.h"
#include "scene/scene_load.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "scene.load";
  s.version = 3;  // 3: part names, declared unit, frame rate from glTF/Collada key times
  s.doc =
      "A scene: a file (.gltf, .glb, .fbx, .dae, .obj, or an OBJ sequence such as arm.####.obj with one file "
      "per "
      "frame) read through Assimp, with meshes, UV sets, normals, node hierarchy, keyframed node animation "
      "(glTF "
      "STEP/LINEAR/CUBICSPLINE as in the file), skinning and morph targets; or a built-in demo: "
      "builtin:pendulum "
      "(the thesis' test set-up: a prism 'arm' swinging over a 'plate', with noise making its end skip); or "
      "host:NAME, meshes per frame that the host application (e.g. Blender through the Python module) "
      "registered. "
      "subdivisions, frame_count, noise_amplitude and seed shape the built-ins and are ignored for files.";
  s.outputs = {{"scene", "scene", "the scene (nodes, meshes, animation)"}};
  ParamSpec source{
      "source", ParamType::InputPath, "builtin:pendulum",
      "scene file, OBJ sequence pattern ('#' = one digit of the frame number), builtin:NAME or host:NAME"};
  ParamSpec subdivisions{
      "subdivisions", ParamType::Int, 0,
      "built-in arm tessellation: 0 = the thesis' 8-vertex prism; s >= 1 = 8 s + 10 vertices "
      "(27 gives the thesis' 226)"};
  subdivisions.min = 0;
  subdivisions.max = 6'000'000;
  ParamSpec frames{"frame_count", ParamType::Int, 256, "built-ins: length of the animation in frames"};
  frames.min = 1;
  frames.max = 10'000'000;
  ParamSpec noise{
      "noise_amplitude", ParamType::Float, 30.0,
      "built-ins: peak lift of the noise on the arm's tilt, degrees (0 = a clean arc with no gaps)"};
  noise.min = 0;
  noise.max = 90;
  ParamSpec seed{"seed", ParamType::Int, 0, "built-ins: noise seed"};
  seed.min = 0;
  ParamSpec fps{
      "fps", ParamType::Float, 0.0,
      "frames per second; 0 = the file's (FBX states one; glTF and Collada: the rate their key times sit "
      "on; else 24), built-ins 24"};
  fps.min = 0;
  ParamSpec unit{"unit", ParamType::String, "",
                 "length of one scene unit (\"cm\", \"m\", \"in\", ...) when the file declares none or "
                 "declares it wrongly; \"\" = the file's (glTF metres, FBX UnitScaleFactor, Collada <unit>)"};
  s.params = {source, subdivisions, frames, noise, seed, fps, unit};
  s.cache = CachePolicy::Disk;
  // An OBJ sequence's frames and a .gltf's external buffers are not the InputPath file itself.
  // A host scene's key is its content.
  s.hash_extra = [](const ParamView& p) {
    const std::string source = p.get_path("source");
    return scene::is_host_source(source) ? scene::host_scene_fingerprint(source)
                                         : scene::source_fingerprint(source);
  };
  return s;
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
  if (scene::is_host_source(source)) {
    auto host = scene::find_host_scene(source).scene;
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
  ctx.set_output("scene", scene::load_scene(source, o));
  ctx.progress(1.0);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
