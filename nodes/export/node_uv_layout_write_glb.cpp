// uv_layout.write_glb: the scratchee alone with the UV layout the maps were made in (thin adapter over
// uv_layout_glb.h).
#include <memory>

#include "export/uv_layout_glb.h"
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
      .type = "uv_layout.write_glb",
      .version = 1,
      .doc =
          "Writes the scratchee (pair 0's) alone as a binary glTF (.glb), in its place at the first sampled "
          "time, with the UV layout the maps were made in as TEXCOORD_0 (glTF's convention: UV 0,0 at the "
          "image's top-left): for a part without UVs, the generated layout, so the maps can be applied in "
          "any program. 'layout' from proximity.filter or proximity.texels, else the samples' UV set; the "
          "layout's name (\"generated\" or the file's UV set) is in the primitive's extras. With "
          "'base_color' the maps show on the part (baseColorTexture, sRGB).",
      .inputs = {{.name = "samples",
                  .type = "samples",
                  .doc = "the scratchee (pair 0's) and its UVs when 'layout' is absent"},
                 {.name = "layout",
                  .type = "uvlayout",
                  .doc = "the UV layout the maps were made in (proximity's 'layout')",
                  .required = false},
                 {.name = "base_color",
                  .type = "image",
                  .doc = "base colour map shown on the part (albedo)",
                  .required = false}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = "uv_layout.glb",
                  .doc = "file to write, relative to --out"}},
      .writes_files = true,
  };
}

void compute(ComputeContext& ctx) {
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples || samples->pair_count() == 0) throw NodeError("samples", "the 'samples' input has no pairs");
  const TriMesh& mesh = samples->scratchee_mesh(0);
  const int set = samples->scratchee_uv_set(0);
  if (set < 0 || size_t(set) >= mesh.uv_sets.size())
    throw NodeError("samples", "the scratchee has no UV set to write");

  gltf::UvLayoutMesh out;
  out.name = samples->pair(0).scratchee;
  out.uv_name = size_t(set) < mesh.uv_set_names.size() ? mesh.uv_set_names[size_t(set)] : "";
  std::vector<glm::vec3> positions;
  if (samples->scratchee_rigid(0)) {
    out.matrix = samples->scratchee_transform(0, 0);
    positions = mesh.positions;
    out.normals = mesh.normals;
  } else {
    samples->scratchee_world_positions(0, 0, positions);  // the mesh's normals are for its rest shape
  }
  std::vector<glm::vec2> uv = mesh.uv_sets[size_t(set)];
  std::vector<glm::uvec3> triangles = mesh.triangles;
  if (auto layout = ctx.input_as<UvLayout>("layout")) {
    if (layout->triangles.size() != mesh.triangles.size())
      throw NodeError("layout", "the layout has " + std::to_string(layout->triangles.size()) +
                                    " triangles, the scratchee " + std::to_string(mesh.triangles.size()));
    uv = layout->uv;
    triangles = layout->triangles;
    if (uv.size() != positions.size() || triangles != mesh.triangles) {
      // A layout on vertices of its own: one vertex per corner.
      std::vector<glm::vec3> p, nrm;
      std::vector<glm::vec2> u;
      for (size_t t = 0; t < triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
          if (triangles[t][k] >= uv.size()) throw NodeError("layout", "a layout triangle is out of range");
          p.push_back(positions[mesh.triangles[t][k]]);
          if (!out.normals.empty()) nrm.push_back(out.normals[mesh.triangles[t][k]]);
          u.push_back(uv[triangles[t][k]]);
        }
        triangles[t] = glm::uvec3(3 * t, 3 * t + 1, 3 * t + 2);
      }
      positions = std::move(p), out.normals = std::move(nrm), uv = std::move(u);
    }
  }
  out.positions = std::move(positions);
  out.uvs = std::move(uv);
  out.triangles = std::move(triangles);
  if (ValuePtr v = ctx.input("base_color")) {
    auto img = std::dynamic_pointer_cast<const Image>(v);
    if (!img || img->tiles.empty()) throw NodeError("base_color", "input 'base_color' is not an image");
    if (img->role == ImageRole::Data)
      throw NodeError("base_color", "expects a colour image (linear light), got a data image");
    out.base_color = &img->first();
  }
  ctx.check_cancelled();
  std::string bytes;
  try {
    bytes = gltf::uv_layout_glb(out, std::string("texgraph ") + version());
  } catch (const std::invalid_argument& e) {
    throw NodeError(ctx.input("layout") ? "layout" : "samples", e.what());
  }
  write_output_file(ctx, "path", [&] { return std::move(bytes); });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
