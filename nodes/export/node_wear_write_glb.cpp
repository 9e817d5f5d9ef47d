// wear.write_glb: wear on the scratchee's vertices, written as a .glb (thin adapter over vertex_wear.h
// and wear_mesh_glb.h).
#include <algorithm>
#include <cmath>
#include <memory>

#include "export/vertex_wear.h"
#include "export/wear_mesh_glb.h"
#include "image/colormap.h"
#include "image/srgb.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/domain/samples.h"
#include "texgraph/node.h"
#include "texgraph/output_file.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// The per-vertex sum that COLOR_0 shows.
constexpr Choice<std::vector<float> gltf::VertexWear::*> kColorBy[] = {
    {"contacts", &gltf::VertexWear::contacts},
    {"depth", &gltf::VertexWear::depth},
    {"wear", &gltf::VertexWear::wear}};

NodeSpec spec() {
  return {
      .type = "wear.write_glb",
      .version = 1,
      .doc =
          "Wear on the scratchee's vertices, independent of UVs: each contact is shared among the corners of "
          "the triangle it landed on by its barycentric weights (vertices at the same position count as one, "
          "so seams do not split the wear). Writes the scratchee as a .glb in its place at the first sampled "
          "time, with per-vertex float attributes _CONTACTS (sum of weights: contacts), _DEPTH (sum of "
          "weight x depth) and _WEAR (sum of weight x Archard wear), and COLOR_0 = heat colours of "
          "'color_by' (t = value / max; vertices with nothing are light grey) so any glTF viewer shows them.",
      .inputs = {{.name = "samples", .type = "samples", .doc = "the scratchee (pair 0's) and its motion"},
                 {.name = "contacts",
                  .type = "contacts",
                  .doc = "contacts from proximity.filter or proximity.texels"}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = "wear_mesh.glb",
                  .doc = "file to write, relative to --out"},
                 {.name = "color_by",
                  .type = ParamType::Enum,
                  .default_value = "wear",
                  .doc = "what COLOR_0 shows: contacts, depth or wear",
                  .choices = choice_names(kColorBy)},
                 {.name = "map",
                  .type = ParamType::Enum,
                  .default_value = "inferno",
                  .doc = "colour ramp of COLOR_0",
                  .choices = choice_names(imaging::kColormaps)}},
      .writes_files = true,
  };
}

// Index of the sampled time nearest to `t` (contacts carry their time as float).
size_t time_index(const std::vector<double>& times, double t) {
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  size_t i = size_t(it - times.begin());
  if (i == times.size()) return times.size() - 1;
  if (i > 0 && t - times[i - 1] < times[i] - t) --i;
  return i;
}

// Each contact of the scratchee's pairs with its barycentric weights on its triangle at its time.
std::vector<gltf::ContactOnTriangle> locate(const ComputeContext& ctx, const Samples& s, const Contacts& c) {
  const std::string scratchee = s.pair(0).scratchee;
  const TriMesh& mesh = s.scratchee_mesh(0);
  std::vector<size_t> order;
  for (size_t i = 0; i < c.size(); ++i)
    if (c.pair[i] < s.pair_count() && s.pair(c.pair[i]).scratchee == scratchee) order.push_back(i);
  std::vector<size_t> when(c.size());
  for (size_t i : order) when[i] = time_index(s.times(), double(c.time[i]));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return when[a] < when[b]; });
  std::vector<gltf::ContactOnTriangle> out(order.size());
  std::vector<glm::vec3> world;
  size_t at = size_t(-1);
  glm::dmat4 M(1.0);
  const bool rigid = s.scratchee_rigid(0);
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    if (c.triangle[i] >= mesh.triangles.size())
      throw NodeError("contacts", "a contact names triangle " + std::to_string(c.triangle[i]) +
                                      " of a scratchee with " + std::to_string(mesh.triangles.size()));
    if (when[i] != at) {
      ctx.check_cancelled();
      at = when[i];
      if (rigid)
        M = s.scratchee_transform(0, at);
      else
        s.scratchee_world_positions(0, at, world);
    }
    const glm::uvec3& t = mesh.triangles[c.triangle[i]];
    glm::dvec3 corner[3];
    for (int j = 0; j < 3; ++j)
      corner[j] =
          rigid ? glm::dvec3(M * glm::dvec4(glm::dvec3(mesh.positions[t[j]]), 1.0)) : glm::dvec3(world[t[j]]);
    out[k] = {c.triangle[i], gltf::barycentric(glm::dvec3(c.position[i]), corner[0], corner[1], corner[2]),
              c.depth[i], c.wear[i]};
  }
  return out;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples || samples->pair_count() == 0) throw NodeError("samples", "the 'samples' input has no pairs");
  auto contacts = ctx.input_as<Contacts>("contacts");
  if (!contacts) throw NodeError("contacts", "the 'contacts' input is not contacts");
  const imaging::ColormapName map = p.get_enum("map", imaging::kColormaps);

  const TriMesh& mesh = samples->scratchee_mesh(0);
  const auto located = locate(ctx, *samples, *contacts);
  if (located.empty())
    ctx.warn("no contacts on '" + samples->pair(0).scratchee +
             "': every vertex of the wear mesh is zero (grey)");
  size_t welded = 0;
  const std::vector<uint32_t> id = gltf::weld_by_position(mesh.positions, welded);
  std::vector<glm::uvec3> welded_triangles(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) welded_triangles[t][k] = id[mesh.triangles[t][k]];
  const gltf::VertexWear per_point = gltf::accumulate_vertex_wear(welded, welded_triangles, located);

  gltf::WearMesh out;
  out.name = samples->pair(0).scratchee;
  out.triangles = mesh.triangles;
  out.normals = mesh.normals;
  const int uv = samples->scratchee_uv_set(0);
  if (uv >= 0 && size_t(uv) < mesh.uv_sets.size() && mesh.uv_sets[size_t(uv)].size() == mesh.positions.size())
    out.uvs = mesh.uv_sets[size_t(uv)];
  if (samples->scratchee_rigid(0)) {
    out.matrix = samples->scratchee_transform(0, 0);
    out.positions = mesh.positions;
  } else {
    samples->scratchee_world_positions(0, 0, out.positions);
    out.normals.clear();  // the mesh's normals are for its rest shape, not this pose
  }
  const size_t n = mesh.positions.size();
  for (auto* v : {&out.wear.contacts, &out.wear.depth, &out.wear.wear}) v->resize(n);
  for (size_t v = 0; v < n; ++v) {
    out.wear.contacts[v] = per_point.contacts[id[v]];
    out.wear.depth[v] = per_point.depth[id[v]];
    out.wear.wear[v] = per_point.wear[id[v]];
  }
  const std::vector<float>& shown = out.wear.*p.get_enum("color_by", kColorBy);
  const float top = shown.empty() ? 0.f : *std::max_element(shown.begin(), shown.end());
  out.colors.resize(n);
  const float grey = imaging::srgb_to_linear(0.8f);  // light grey: apart from every ramp's low end
  for (size_t v = 0; v < n; ++v) {
    if (!(shown[v] > 0.f) || !(top > 0.f)) {
      out.colors[v] = glm::vec3(grey);
      continue;
    }
    const auto d = imaging::colormap_display(map, shown[v] / top);
    out.colors[v] = {imaging::srgb_to_linear(d[0]), imaging::srgb_to_linear(d[1]),
                     imaging::srgb_to_linear(d[2])};
  }
  write_output_file(ctx, "path",
                    [&] { return gltf::wear_mesh_glb(out, std::string("texgraph ") + version()); });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
