#include "scene/lazy_samples.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "scene/animation_eval.h"
#include "scene/name_match.h"
#include "scene/part_select.h"
#include "scene/uv_layout_cache.h"
#include "texgraph/domain/scene_error.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct LazySamples::Object {
  uint32_t node = 0;  // the node that places every part when rigid
  std::string name;
  std::vector<MeshInstance> parts;
  std::vector<std::vector<glm::uvec3>> triangles;  // per part: the triangles the selector picked
  bool rigid = true;
  // As a scratcher.
  bool has_points = false;
  std::vector<SurfacePoint> points;
  std::vector<glm::dvec3> local_points;       // rigid: node-space position of each point
  std::vector<std::vector<uint32_t>> needed;  // deforming: per part, the vertices the points use
  std::vector<glm::uvec3> point_slots;  // deforming: per point, indices into the concatenated needed lists
  std::vector<size_t> needed_offset;    // start of each part in the concatenated needed lists
  std::vector<glm::uvec3> surface_triangles;  // all parts' triangles, indices into all parts' vertices
  // As a scratchee.
  bool has_mesh = false;
  TriMesh mesh;
  int uv_index = 0;
  std::vector<uint32_t> vertex_offset;  // start of each part's vertices in mesh
  // With a generated UV layout, mesh's vertices are split at the chart seams: per mesh vertex, the
  // vertex of the concatenated parts it copies. Empty otherwise.
  std::vector<uint32_t> layout_source;
};

namespace {

bool all_finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

std::string frame_text(double f) {
  std::ostringstream s;
  s << f;
  return s.str();
}

// The object's vertices as distinct surface points: vertices split at UV or normal seams (and
// glTF/FBX vertices duplicated per face) count once, like the DCC's own vertices in the thesis.
std::vector<SurfacePoint> distinct_vertices(const Scene& scene, const std::vector<MeshInstance>& parts,
                                            const std::vector<std::vector<glm::uvec3>>& triangles) {
  std::vector<SurfacePoint> out;
  struct KeyHash {
    size_t operator()(const Hash128& h) const { return size_t(h.lo ^ (h.hi * 0x9E3779B97F4A7C15ull)); }
  };
  std::unordered_map<Hash128, uint32_t, KeyHash> seen;
  for (uint32_t part = 0; part < parts.size(); ++part) {
    const SceneMesh& m = scene.meshes[parts[part].mesh()];
    const auto& rest = parts[part].rest_positions();
    // A part that is some of a mesh's triangles samples only their vertices.
    std::vector<bool> used(m.positions.size(), triangles[part].size() == m.triangles.size());
    for (const auto& t : triangles[part])
      for (int c = 0; c < 3; ++c) used[t[c]] = true;
    for (uint32_t v = 0; v < m.positions.size(); ++v) {
      if (!used[v]) continue;
      Hasher h;
      if (!m.point_ids.empty()) {
        h.u64(1).u64(parts[part].mesh()).u64(m.point_ids[v]);
      } else {
        h.u64(2).bytes(&rest[v], sizeof(rest[v]));
        if (m.skinned()) {
          for (uint32_t i = m.influence_offsets[v]; i < m.influence_offsets[v + 1]; ++i) {
            const BoneRef& b = m.bones[m.influence_bones[i]];
            h.u64(b.node).bytes(&b.offset, sizeof(b.offset)).bytes(&m.influence_weights[i], sizeof(float));
          }
        }
        for (const auto& d : m.morph_deltas) h.bytes(&d[v], sizeof(d[v]));
        for (const auto& f : m.sequence_positions) h.bytes(&f[v], sizeof(f[v]));
      }
      if (seen.emplace(h.finish(), uint32_t(out.size())).second)
        out.push_back({part, glm::uvec3(v), {1, 0, 0}});
    }
  }
  return out;
}

// The surface-sampling threshold in scene units: SceneError (Threshold) for a unit the scene does not
// declare (to_scene_units names its own param, which a kernel has none of).
double threshold_in_scene_units(const Length& threshold, double metres_per_unit) {
  try {
    return to_scene_units(threshold, metres_per_unit, "threshold");
  } catch (const NodeError& e) {
    throw SceneError(SceneInput::Threshold, e.what());
  }
}

int pick_uv_set(const TriMesh& mesh, const std::string& object, const std::string& want) {
  if (mesh.uv_sets.empty())
    throw SceneError(SceneInput::UvSet,
                     "scratchee '" + object + "' has no UVs to pick '" + want +
                         "' from; \"generate\" (or \"auto\") maps contacts through a generated UV layout");
  std::string have;
  for (size_t i = 0; i < mesh.uv_sets.size(); ++i)
    have += (i ? ", " : "") + std::to_string(i) +
            (mesh.uv_set_names[i].empty() ? "" : " '" + mesh.uv_set_names[i] + "'");
  // "auto": the set the material shows its base colour texture through, so contacts land on the texels the
  // artist painted (docs/conventions.md); the first set when the material names none.
  if (want == "auto")
    return mesh.texture_uv_set >= 0 && size_t(mesh.texture_uv_set) < mesh.uv_sets.size() ? mesh.texture_uv_set
                                                                                         : 0;
  const bool numeric =
      !want.empty() && std::all_of(want.begin(), want.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (numeric) {
    const size_t idx = want.size() > 6 ? size_t(-1) : size_t(std::stoul(want));
    if (idx < mesh.uv_sets.size()) return int(idx);
  } else {
    for (size_t i = 0; i < mesh.uv_set_names.size(); ++i)
      if (mesh.uv_set_names[i] == want) return int(i);
  }
  throw SceneError(SceneInput::UvSet,
                   "scratchee '" + object + "' has no UV set '" + want + "'; its UV sets are: " + have);
}

// Replaces the scratchee's mesh by a copy split at the charts of a generated UV layout, which becomes
// its last UV set (the file's sets, if any, are kept on the split vertices). Vertices of different
// parts never weld, so parts that only touch are charted apart.
// The layout depends on the rest mesh only and is kept per process (uv_layout_cache.h): returns true
// when it was reused rather than computed.
bool add_generated_uvs(TriMesh& tm, const std::string& object, const std::vector<uint32_t>& vertex_offset,
                       std::vector<uint32_t>& source) {
  std::vector<uint32_t> part(tm.positions.size());
  for (size_t p = 0; p < vertex_offset.size(); ++p)
    std::fill(part.begin() + vertex_offset[p],
              p + 1 < vertex_offset.size() ? part.begin() + vertex_offset[p + 1] : part.end(), uint32_t(p));
  std::shared_ptr<const GeneratedUvs> layout;
  bool reused = false;
  try {
    layout = generate_uvs_cached(tm.positions, tm.triangles, part, {}, &reused);
  } catch (const std::invalid_argument& e) {
    throw SceneError(SceneInput::UvSet, "cannot lay out UVs for scratchee '" + object + "': " + e.what());
  }
  const GeneratedUvs& g = *layout;
  auto remap = [&](auto& v) {
    auto copy = v;
    v.resize(g.source_vertex.size());
    for (size_t i = 0; i < g.source_vertex.size(); ++i) v[i] = copy[g.source_vertex[i]];
  };
  remap(tm.positions);
  if (!tm.normals.empty()) remap(tm.normals);
  for (auto& set : tm.uv_sets) remap(set);
  tm.uv_sets.push_back(g.uv);
  tm.uv_set_names.push_back("generated");
  tm.triangles = g.triangles;
  source = g.source_vertex;
  return reused;
}

// The parts the selectors pick and the pairs of them (indices into the parts), in the order the
// settings give them. Throws SceneError naming the setting when a selector picks nothing.
std::pair<std::vector<ScenePart>, std::vector<std::pair<size_t, size_t>>> resolve_pairs(
    const Scene& scene, const SampleSettings& s) {
  std::vector<ScenePart> parts;
  std::vector<std::pair<size_t, size_t>> part_pairs;
  auto index_of = [&](ScenePart&& part) {
    for (size_t i = 0; i < parts.size(); ++i)
      if (parts[i].name == part.name) return i;
    parts.push_back(std::move(part));
    return parts.size() - 1;
  };
  auto add_product = [&](std::vector<ScenePart> a, std::vector<ScenePart> b) {
    std::vector<size_t> ia, ib;
    for (auto& p : a) ia.push_back(index_of(std::move(p)));
    for (auto& p : b) ib.push_back(index_of(std::move(p)));
    for (size_t x : ia)
      for (size_t y : ib)
        if (x != y &&
            std::find(part_pairs.begin(), part_pairs.end(), std::make_pair(x, y)) == part_pairs.end())
          part_pairs.emplace_back(x, y);
  };
  if (!s.pairs.empty()) {
    for (const auto& p : s.pairs) {
      const size_t gt = p.find('>');
      if (gt == std::string::npos || gt == 0 || gt + 1 == p.size())
        throw SceneError(SceneInput::Pairs, "'" + p + "' is not of the form SCRATCHER>SCRATCHEE");
      add_product(select_parts(scene, {p.substr(0, gt)}, SceneInput::Pairs),
                  select_parts(scene, {p.substr(gt + 1)}, SceneInput::Pairs));
    }
  } else {
    add_product(select_parts(scene, s.scratcher, SceneInput::Scratcher),
                select_parts(scene, s.scratchee, SceneInput::Scratchee));
  }
  if (part_pairs.empty())
    throw SceneError(s.pairs.empty() ? SceneInput::Scratchee : SceneInput::Pairs,
                     "no pairs: an object cannot scratch itself");

  return {std::move(parts), std::move(part_pairs)};
}

}  // namespace

void check_selectors(const Scene& scene, const SampleSettings& settings) {
  check_settings(settings);
  resolve_pairs(scene, settings);
}

void check_settings(const SampleSettings& s) {
  if (!s.frames_auto && s.first_frame > s.last_frame)
    throw SceneError(SceneInput::Frames, "reversed frame range [" + std::to_string(s.first_frame) + ", " +
                                             std::to_string(s.last_frame) +
                                             "]: the first frame must not be after the last");
  if (s.substeps < 1) throw SceneError(SceneInput::Substeps, "must be at least 1");
  if (!std::isfinite(s.fps) || s.fps < 0)
    throw SceneError(SceneInput::Fps, "must be >= 0 (0 = the scene's frame rate)");
  const double span = double(s.last_frame) - double(s.first_frame) + 1.0;
  if (!s.frames_auto && span * double(s.substeps) > double(kMaxSampleTimes))
    throw SceneError(SceneInput::Frames, "frames x substeps = " + frame_text(span * double(s.substeps)) +
                                             " sampled times (limit " + std::to_string(kMaxSampleTimes) +
                                             ")");
  if (s.sampling == SamplingMode::Surface && s.threshold.value < 0 &&
      (!std::isfinite(s.density) || !(s.density > 0)))
    throw SceneError(SceneInput::Density, "must be a positive number of points per square unit");
  if (!std::isfinite(s.spacing) || !(s.spacing > 0))
    throw SceneError(SceneInput::Spacing, "must be a positive fraction of the threshold");
}

std::shared_ptr<const LazySamples> LazySamples::create(ScenePtr scene_ptr, const SampleSettings& s) {
  if (!scene_ptr) throw SceneError(SceneInput::Scene, "no scene");
  const Scene& scene = *scene_ptr;
  check_settings(s);

  std::shared_ptr<LazySamples> out(new LazySamples());
  out->scene_ = scene_ptr;
  out->settings_ = s;
  out->fps_ = s.fps > 0 ? s.fps : scene.fps;
  if (!(out->fps_ > 0)) throw SceneError(SceneInput::Fps, "the scene has no usable frame rate; set fps");
  // The animation's own frames at the rate in use.
  const bool animated = scene.time_end > scene.time_begin;
  Scene timing;
  timing.fps = out->fps_;
  timing.time_begin = scene.time_begin, timing.time_end = scene.time_end;
  timing.range_first = scene.range_first, timing.range_last = scene.range_last;
  const auto own = timing.frame_range();
  std::tie(out->first_, out->last_) = s.frames_auto ? own : std::make_pair(s.first_frame, s.last_frame);
  const double span = double(out->last_) - double(out->first_) + 1.0;
  if (span * double(s.substeps) > double(kMaxSampleTimes))
    throw SceneError(SceneInput::Frames, "frames x substeps = " + frame_text(span * double(s.substeps)) +
                                             " sampled times (limit " + std::to_string(kMaxSampleTimes) +
                                             ")");
  const std::string rate = frame_text(out->fps_) + " fps" +
                           (s.fps > 0             ? " (set)"
                            : scene.fps_from_file ? " (the file's)"
                                                  : " (assumed: the file states none)");
  if (!animated) {
    out->warnings_.push_back("the scene has no animation: every sampled frame shows the same pose");
  } else if (out->first_ < own.first || out->last_ > own.second) {
    const int64_t before = std::max<int64_t>(0, std::min(own.first, out->last_ + 1) - out->first_);
    const int64_t after = std::max<int64_t>(0, out->last_ - std::max(own.second, out->first_ - 1));
    std::string w = "frames [" + std::to_string(out->first_) + ", " + std::to_string(out->last_) +
                    "] go outside the animation's own range [" + std::to_string(own.first) + ", " +
                    std::to_string(own.second) + "] at " + rate + ": ";
    if (before) w += std::to_string(before) + " frame(s) before it hold the first pose";
    if (before && after) w += " and ";
    if (after) w += std::to_string(after) + " frame(s) after it hold the last pose";
    w += ", piling contacts onto the texels under a still pose";
    out->warnings_.push_back(w);
  }
  if (out->first_ < 0 && !(animated && out->first_ >= own.first))
    out->warnings_.push_back("frames start at " + std::to_string(out->first_) +
                             ": negative frame numbers are before time 0");
  const size_t n_times = size_t(span) * size_t(s.substeps);
  out->times_.resize(n_times);
  out->frames_.resize(n_times);
  for (size_t i = 0; i < n_times; ++i) {
    const double f = double(out->first_) + double(i / size_t(s.substeps)) +
                     double(i % size_t(s.substeps)) / double(s.substeps);
    out->frames_[i] = f;
    out->times_[i] = f / out->fps_;
  }

  // Pairs of parts, by name (a part cannot scratch itself).
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda below.
  const auto resolved = resolve_pairs(scene, s);
  const std::vector<ScenePart>& parts = resolved.first;
  const std::vector<std::pair<size_t, size_t>>& part_pairs = resolved.second;

  std::map<size_t, size_t> object_of;
  auto object = [&](size_t index) {
    if (object_of.count(index)) return;
    const ScenePart& sp = parts[index];
    auto o = std::make_shared<Object>();
    o->name = sp.name;
    o->node = sp.pieces.empty() ? 0 : sp.pieces[0].node;
    for (const auto& piece : sp.pieces) {
      o->parts.emplace_back(scene, piece.node, piece.mesh);
      o->rigid = o->rigid && o->parts.back().rigid() && piece.node == o->node;
      const auto& all = scene.meshes[piece.mesh].triangles;
      o->triangles.emplace_back();
      if (piece.all)
        o->triangles.back() = all;
      else
        for (uint32_t t : piece.triangles) o->triangles.back().push_back(all[t]);
    }
    object_of[index] = out->objects_.size();
    out->objects_.push_back(o);
  };
  for (auto [a, b] : part_pairs) {
    object(a);
    object(b);
    out->pairs_.push_back({object_of[a], object_of[b]});
  }

  // Transforms must be finite at every sampled time for every node the pairs depend on.
  std::vector<uint32_t> watched;
  for (const auto& o : out->objects_)
    for (const auto& part : o->parts) {
      watched.push_back(part.node());
      for (const auto& b : scene.meshes[part.mesh()].bones) watched.push_back(b.node);
    }
  std::sort(watched.begin(), watched.end());
  watched.erase(std::unique(watched.begin(), watched.end()), watched.end());
  bool any_animated = false;
  for (uint32_t n : watched) any_animated = any_animated || transform_animated(scene, n);
  {
    std::vector<glm::dmat4> world;
    for (size_t i = 0; i < (any_animated ? n_times : std::min<size_t>(n_times, 1)); ++i) {
      world_transforms(scene, out->times_[i], world);
      for (uint32_t n : watched)
        if (!all_finite(world[n]))
          throw SceneError(SceneInput::Frames,
                           "node '" + scene.nodes[n].name +
                               "' has a non-finite (NaN or infinite) transform at frame " +
                               frame_text(out->frames_[i]));
    }
  }

  for (const auto& pr : out->pairs_) {
    Object& scratcher = *out->objects_[pr.scratcher];
    Object& scratchee = *out->objects_[pr.scratchee];
    if (!scratcher.has_points) {
      scratcher.has_points = true;
      if (s.sampling == SamplingMode::Vertices) {
        scratcher.points = distinct_vertices(scene, scratcher.parts, scratcher.triangles);
      } else {
        // Areas in world space at the first sampled time, so the density is per square scene unit.
        PoseRate pose;
        evaluate_pose(scene, out->times_[0], out->fps_, pose);
        std::vector<AreaTriangle> tris;
        double area = 0;
        for (uint32_t part = 0; part < scratcher.parts.size(); ++part) {
          std::vector<glm::dvec3> world(scratcher.parts[part].vertex_count());
          scratcher.parts[part].evaluate(pose, nullptr, 0, world.data(), nullptr);
          for (const auto& t : scratcher.triangles[part]) {
            const double a = 0.5 * glm::length(glm::cross(world[t.y] - world[t.x], world[t.z] - world[t.x]));
            tris.push_back({part, t, a});
            area += a;
          }
        }
        double density = s.density;
        if (s.threshold.value >= 0) {
          const double spacing = s.spacing * threshold_in_scene_units(s.threshold, scene.metres_per_unit);
          if (!(spacing > 0))
            throw SceneError(SceneInput::Threshold, "must be positive to space surface points by it");
          density = 1.0 / (spacing * spacing);
        }
        const size_t count = surface_point_count(area, density);
        if (count == 0)
          throw SceneError(SceneInput::Scratcher,
                           "scratcher '" + scratcher.name + "' has no surface area to sample");
        if (count > kMaxSurfacePoints) {
          const std::string why = s.threshold.value >= 0
                                      ? "points spaced " + frame_text(1 / std::sqrt(density)) + " apart (" +
                                            frame_text(s.spacing) + " x the threshold)"
                                      : "density " + frame_text(density);
          throw SceneError(s.threshold.value >= 0 ? SceneInput::Threshold : SceneInput::Density,
                           why + " over " + frame_text(area) + " square units gives " +
                               std::to_string(count) + " points (limit " + std::to_string(kMaxSurfacePoints) +
                               ")");
        }
        scratcher.points = sample_surface(tris, count, s.seed);
      }
      for (uint32_t part = 0, base = 0; part < scratcher.parts.size(); ++part) {
        for (const auto& t : scratcher.triangles[part])
          scratcher.surface_triangles.push_back(t + glm::uvec3(base));
        base += uint32_t(scratcher.parts[part].vertex_count());
      }
      if (scratcher.points.empty())
        throw SceneError(SceneInput::Scratcher,
                         "scratcher '" + scratcher.name + "' has no vertices to sample");
      for (const auto& part : scratcher.parts)
        for (const auto& p : part.rest_positions())
          if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw SceneError(SceneInput::Scratcher,
                             "scratcher '" + scratcher.name + "' has non-finite vertex positions");
      if (scratcher.rigid) {
        scratcher.local_points.reserve(scratcher.points.size());
        for (const auto& p : scratcher.points) {
          const auto& rest = scratcher.parts[p.part].rest_positions();
          scratcher.local_points.push_back(p.bary.x * rest[p.v.x] + p.bary.y * rest[p.v.y] +
                                           p.bary.z * rest[p.v.z]);
        }
      } else {
        scratcher.needed.resize(scratcher.parts.size());
        for (const auto& p : scratcher.points)
          for (int k = 0; k < 3; ++k) scratcher.needed[p.part].push_back(p.v[k]);
        size_t offset = 0;
        std::vector<std::unordered_map<uint32_t, uint32_t>> slot(scratcher.parts.size());
        for (size_t part = 0; part < scratcher.parts.size(); ++part) {
          auto& nd = scratcher.needed[part];
          std::sort(nd.begin(), nd.end());
          nd.erase(std::unique(nd.begin(), nd.end()), nd.end());
          scratcher.needed_offset.push_back(offset);
          for (size_t i = 0; i < nd.size(); ++i) slot[part][nd[i]] = uint32_t(offset + i);
          offset += nd.size();
        }
        for (const auto& p : scratcher.points)
          scratcher.point_slots.emplace_back(slot[p.part][p.v.x], slot[p.part][p.v.y], slot[p.part][p.v.z]);
      }
    }
    if (!scratchee.has_mesh) {
      scratchee.has_mesh = true;
      TriMesh& tm = scratchee.mesh;
      size_t n_uv = size_t(-1);
      for (const auto& part : scratchee.parts)
        n_uv = std::min(n_uv, scene.meshes[part.mesh()].uv_sets.size());
      tm.uv_sets.resize(n_uv);
      tm.uv_set_names =
          std::vector<std::string>(scene.meshes[scratchee.parts[0].mesh()].uv_set_names.begin(),
                                   scene.meshes[scratchee.parts[0].mesh()].uv_set_names.begin() + long(n_uv));
      tm.texture_uv_set = scene.meshes[scratchee.parts[0].mesh()].texture_uv_set;
      for (size_t pi = 0; pi < scratchee.parts.size(); ++pi) {
        const MeshInstance& part = scratchee.parts[pi];
        const SceneMesh& m = scene.meshes[part.mesh()];
        const uint32_t base = uint32_t(tm.positions.size());
        scratchee.vertex_offset.push_back(base);
        for (const auto& p : part.rest_positions()) {
          if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw SceneError(SceneInput::Scratchee,
                             "scratchee '" + scratchee.name + "' has non-finite vertex positions");
          tm.positions.emplace_back(p);
        }
        if (m.normals.size() == m.positions.size())
          tm.normals.insert(tm.normals.end(), m.normals.begin(), m.normals.end());
        for (size_t k = 0; k < n_uv; ++k)
          tm.uv_sets[k].insert(tm.uv_sets[k].end(), m.uv_sets[k].begin(), m.uv_sets[k].end());
        for (const auto& t : scratchee.triangles[pi]) tm.triangles.push_back(t + glm::uvec3(base));
      }
      if (tm.normals.size() != tm.positions.size())
        tm.normals.clear();  // some part had none: use geometric ones
      if (tm.triangles.empty())
        throw SceneError(SceneInput::Scratchee, "scratchee '" + scratchee.name + "' has no triangles");
      const bool fallback = s.uv_set == "auto" && tm.uv_sets.empty();
      if (s.uv_set == "generate" || fallback) {
        out->layout_reused_ =
            add_generated_uvs(tm, scratchee.name, scratchee.vertex_offset, scratchee.layout_source);
        out->layout_generated_ = true;
        scratchee.uv_index = int(tm.uv_sets.size()) - 1;
        if (fallback)
          out->warnings_.push_back("scratchee '" + scratchee.name +
                                   "' has no UVs: maps use a generated UV layout (uv_set \"generate\" "
                                   "asks for it without this warning)");
      } else {
        scratchee.uv_index = pick_uv_set(tm, scratchee.name, s.uv_set);
      }
    }
  }
  return out;
}

Samples::Pair LazySamples::pair(size_t p) const {
  return {objects_[pairs_.at(p).scratcher]->name, objects_[pairs_.at(p).scratchee]->name};
}

size_t LazySamples::point_count(size_t p) const { return objects_[pairs_.at(p).scratcher]->points.size(); }

void LazySamples::scratcher_points(size_t p, size_t t, std::vector<glm::vec3>& positions,
                                   std::vector<glm::vec3>& velocities) const {
  const Object& o = *objects_[pairs_.at(p).scratcher];
  const double time = times_.at(t);
  const size_t n = o.points.size();
  positions.resize(n);
  velocities.resize(n);
  if (o.rigid) {
    const glm::dmat4 M = world_transform(*scene_, o.node, time);
    double t0, t1;
    velocity_window(*scene_, time, t0, t1);
    const glm::dmat4 M_rate =
        (world_transform(*scene_, o.node, t1) - world_transform(*scene_, o.node, t0)) / (t1 - t0);
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec4 q(o.local_points[i], 1.0);
      positions[i] = glm::vec3(M * q);
      velocities[i] = glm::vec3(M_rate * q);
    }
    return;
  }
  PoseRate pose;
  evaluate_pose(*scene_, time, fps_, pose);
  const size_t total = o.needed_offset.empty() ? 0 : o.needed_offset.back() + o.needed.back().size();
  // Per-thread scratch: a 100k-vertex skin would otherwise map and fault in megabytes per call.
  thread_local std::vector<glm::dvec3> pos, vel;
  pos.resize(total);
  vel.resize(total);
  for (size_t part = 0; part < o.parts.size(); ++part)
    if (!o.needed[part].empty())
      o.parts[part].evaluate(pose, o.needed[part].data(), o.needed[part].size(),
                             pos.data() + o.needed_offset[part], vel.data() + o.needed_offset[part]);
  if (settings_.sampling == SamplingMode::Vertices) {  // one vertex per point: no blending
    for (size_t i = 0; i < n; ++i) {
      const uint32_t s = o.point_slots[i].x;
      positions[i] = glm::vec3(pos[s]);
      velocities[i] = glm::vec3(vel[s]);
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3& b = o.points[i].bary;
    const glm::uvec3& s = o.point_slots[i];
    positions[i] = glm::vec3(b.x * pos[s.x] + b.y * pos[s.y] + b.z * pos[s.z]);
    velocities[i] = glm::vec3(b.x * vel[s.x] + b.y * vel[s.y] + b.z * vel[s.z]);
  }
}

const TriMesh& LazySamples::scratchee_mesh(size_t p) const { return objects_[pairs_.at(p).scratchee]->mesh; }
int LazySamples::scratchee_uv_set(size_t p) const { return objects_[pairs_.at(p).scratchee]->uv_index; }
bool LazySamples::scratchee_rigid(size_t p) const { return objects_[pairs_.at(p).scratchee]->rigid; }

glm::dmat4 LazySamples::scratchee_transform(size_t p, size_t t) const {
  return world_transform(*scene_, objects_[pairs_.at(p).scratchee]->node, times_.at(t));
}

void LazySamples::scratchee_world_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const {
  const Object& o = *objects_[pairs_.at(p).scratchee];
  positions.resize(o.mesh.positions.size());
  if (o.rigid) {
    const glm::dmat4 M = scratchee_transform(p, t);
    for (size_t i = 0; i < positions.size(); ++i)
      positions[i] = glm::vec3(M * glm::dvec4(glm::dvec3(o.mesh.positions[i]), 1.0));
    return;
  }
  PoseRate pose;
  evaluate_pose(*scene_, times_.at(t), fps_, pose);
  std::vector<glm::dvec3> world;
  std::vector<glm::vec3> parts_order;
  std::vector<glm::vec3>& dst = o.layout_source.empty() ? positions : parts_order;
  if (!o.layout_source.empty())
    dst.resize(o.vertex_offset.empty() ? 0 : o.vertex_offset.back() + o.parts.back().vertex_count());
  for (size_t part = 0; part < o.parts.size(); ++part) {
    world.resize(o.parts[part].vertex_count());
    o.parts[part].evaluate(pose, nullptr, 0, world.data(), nullptr);
    for (size_t v = 0; v < world.size(); ++v) dst[o.vertex_offset[part] + v] = glm::vec3(world[v]);
  }
  for (size_t i = 0; i < o.layout_source.size(); ++i) positions[i] = parts_order[o.layout_source[i]];
}

const std::vector<glm::uvec3>& LazySamples::scratcher_triangles(size_t p) const {
  return objects_[pairs_.at(p).scratcher]->surface_triangles;
}

void LazySamples::scratcher_surface_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const {
  const Object& o = *objects_[pairs_.at(p).scratcher];
  const double time = times_.at(t);
  size_t total = 0;
  for (const auto& part : o.parts) total += part.vertex_count();
  positions.resize(total);
  size_t base = 0;
  if (o.rigid) {
    const glm::dmat4 M = world_transform(*scene_, o.node, time);
    for (const auto& part : o.parts)
      for (const auto& q : part.rest_positions()) positions[base++] = glm::vec3(M * glm::dvec4(q, 1.0));
    return;
  }
  PoseRate pose;
  evaluate_pose(*scene_, time, fps_, pose);
  std::vector<glm::dvec3> world;
  for (const auto& part : o.parts) {
    world.resize(part.vertex_count());
    part.evaluate(pose, nullptr, 0, world.data(), nullptr);
    for (const auto& q : world) positions[base++] = glm::vec3(q);
  }
}

std::vector<std::shared_ptr<const LazySamples>> LazySamples::by_scratchee(
    const std::shared_ptr<const LazySamples>& all) {
  const auto& pairs = all->pairs_;
  std::vector<size_t> scratchees;
  for (const PairRef& p : pairs)
    if (std::find(scratchees.begin(), scratchees.end(), p.scratchee) == scratchees.end())
      scratchees.push_back(p.scratchee);
  if (scratchees.size() <= 1) return {all};
  std::vector<std::shared_ptr<const LazySamples>> out;
  for (size_t scratchee : scratchees) {
    std::shared_ptr<LazySamples> one(new LazySamples(*all));
    one->pairs_.clear();
    one->subset_.clear();
    for (size_t p = 0; p < pairs.size(); ++p)
      if (pairs[p].scratchee == scratchee) {
        one->pairs_.push_back(pairs[p]);
        one->subset_.push_back(all->subset_.empty() ? p : all->subset_[p]);
      }
    out.push_back(std::move(one));
  }
  return out;
}

size_t LazySamples::byte_size() const {
  size_t n = sizeof(*this) + times_.size() * 16 + scene_->byte_size();
  for (const auto& o : objects_) {
    n += o->points.size() * sizeof(SurfacePoint) + o->local_points.size() * sizeof(glm::dvec3) +
         o->point_slots.size() * sizeof(glm::uvec3);
    n += o->mesh.positions.size() * (24 + 8 * o->mesh.uv_sets.size()) + o->mesh.triangles.size() * 12;
    n += o->layout_source.size() * sizeof(uint32_t);
    for (const auto& part : o->parts) n += part.rest_positions().size() * sizeof(glm::dvec3);
  }
  return n;
}

std::string LazySamples::summary() const {
  std::ostringstream s;
  s << pairs_.size() << (pairs_.size() == 1 ? " pair, " : " pairs, ") << times_.size() << " times";
  if (!pairs_.empty())
    s << ", " << point_count(0) << " points (" << pair(0).scratcher << " on " << pair(0).scratchee << ")";
  if (layout_generated_) s << ", generated UV layout " << (layout_reused_ ? "reused" : "computed");
  return s.str();
}

// ---- serialization: the settings, then the scene ----------------------------------------------

namespace {
constexpr uint64_t kSamplesMagic = 0x33534d5353475854ull;  // "TXGSSMS3"
void write_list(std::ostream& o, const std::vector<std::string>& v) {
  io::write_u64(o, v.size());
  for (const auto& s : v) io::write_string(o, s);
}
std::vector<std::string> read_list(std::istream& i) {
  const uint64_t n = io::read_u64(i);
  if (n > 100000) throw std::runtime_error("samples: corrupt list");
  std::vector<std::string> v(n);
  for (auto& s : v) s = io::read_string(i);
  return v;
}
}  // namespace

bool LazySamples::serialize(std::ostream& o) const {
  io::write_u64(o, kSamplesMagic);
  write_list(o, settings_.scratcher);
  write_list(o, settings_.scratchee);
  write_list(o, settings_.pairs);
  io::write_u64(o, settings_.frames_auto ? 1 : 0);
  io::write_u64(o, uint64_t(settings_.first_frame));
  io::write_u64(o, uint64_t(settings_.last_frame));
  io::write_u64(o, uint64_t(settings_.substeps));
  io::write_f64(o, settings_.fps);
  io::write_u64(o, uint64_t(settings_.sampling));
  io::write_f64(o, settings_.density);
  io::write_u64(o, settings_.seed);
  io::write_string(o, settings_.uv_set);
  io::write_f64(o, settings_.threshold.value);
  io::write_f64(o, settings_.threshold.metres);
  io::write_string(o, settings_.threshold.unit);
  io::write_f64(o, settings_.spacing);
  io::write_pod_vector(o, subset_);
  return scene_->serialize(o);
}

ValuePtr LazySamples::read(std::istream& i) {
  if (io::read_u64(i) != kSamplesMagic) throw std::runtime_error("samples: bad magic or version");
  SampleSettings s;
  s.scratcher = read_list(i);
  s.scratchee = read_list(i);
  s.pairs = read_list(i);
  s.frames_auto = io::read_u64(i) != 0;
  s.first_frame = int64_t(io::read_u64(i));
  s.last_frame = int64_t(io::read_u64(i));
  s.substeps = int64_t(io::read_u64(i));
  s.fps = io::read_f64(i);
  const uint64_t mode = io::read_u64(i);
  if (mode > 1) throw std::runtime_error("samples: corrupt sampling mode");
  s.sampling = SamplingMode(mode);
  s.density = io::read_f64(i);
  s.seed = io::read_u64(i);
  s.uv_set = io::read_string(i);
  s.threshold.value = io::read_f64(i);
  s.threshold.metres = io::read_f64(i);
  s.threshold.unit = io::read_string(i);
  s.spacing = io::read_f64(i);
  const auto subset = io::read_pod_vector<uint64_t>(i, 1 << 24);
  auto scene = std::static_pointer_cast<const Scene>(Scene::read(i));
  try {
    auto all = create(scene, s);
    if (subset.empty()) return all;
    std::shared_ptr<LazySamples> one(new LazySamples(*all));
    one->pairs_.clear();
    for (uint64_t p : subset) {
      if (p >= all->pairs_.size()) throw std::runtime_error("samples: corrupt pair subset");
      one->pairs_.push_back(all->pairs_[p]);
    }
    one->subset_ = subset;
    return one;
  } catch (const SceneError& e) {
    throw std::runtime_error(std::string("samples: ") + e.what());
  }
}

TEXGRAPH_REGISTER_VALUE("samples", LazySamples::read);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
