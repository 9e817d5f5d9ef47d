#include "proximity/triangle_bvh.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "proximity/closest_point.h"
#include "texgraph/huge_page_allocator.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
namespace {

// One device per process: creating a device costs milliseconds and Embree shares TBB's threads anyway.
RTCDevice device() {
  static RTCDevice dev = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d)
      throw std::runtime_error("Embree: cannot create a device (error " +
                               std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    return d;
  }();
  return dev;
}

void check_device(const char* what) {
  RTCError e = rtcGetDeviceError(device());
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " + std::to_string(int(e)) +
                             ")");
}

// Pads the traversal radius so triangles at exactly the current best distance are still visited
// (ties then resolve by index, not by traversal order) and boxes at the bound are never lost to
// rounding in Embree's box-distance test.
inline float padded(float r) { return r * (1.f + 1e-5f) + 1e-30f; }

struct QueryState {
  const PreparedTriangle* t;
  glm::vec3 q;
  float limit2;  // squared padded radius: farther triangles are not candidates
  ClosestHit best;
  const char* prefetch_base;
  size_t prefetch_stride;
};

bool point_query(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  const uint32_t prim = args->primID;
  const TrianglePoint cp = closest_on_prepared(s->q, s->t[prim]);
  const glm::vec3 d = cp.point - s->q;
  const float d2 = glm::dot(d, d);
  if (!(d2 <= s->limit2)) return false;
  if (d2 < s->best.distance2) {
    s->best = {prim, cp.b1, cp.b2, cp.point, d2};
    if (s->prefetch_base) __builtin_prefetch(s->prefetch_base + size_t(prim) * s->prefetch_stride);
    // Only a strictly closer triangle can shrink the radius: the square root is paid once per improvement.
    const float r = padded(std::sqrt(d2));
    if (r < args->query->radius) {
      args->query->radius = r;
      s->limit2 = r * r;
      return true;
    }
  } else if (d2 == s->best.distance2 && prim < s->best.triangle) {
    s->best = {prim, cp.b1, cp.b2, cp.point, d2};
  }
  return false;
}

struct CollectState {
  const PreparedTriangle* t;
  glm::vec3 q;
  float limit2;
  std::vector<std::pair<float, uint32_t>>* out;
};

bool collect_query(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<CollectState*>(args->userPtr);
  const TrianglePoint cp = closest_on_prepared(s->q, s->t[args->primID]);
  const glm::vec3 d = cp.point - s->q;
  const float d2 = glm::dot(d, d);
  if (d2 <= s->limit2) s->out->push_back({std::sqrt(d2), args->primID});
  return false;
}

// closest and collect at once: each triangle within the traversal radius is kept with its squared
// distance, and the radius shrinks to what both still need as the closest improves.
struct BothState {
  const PreparedTriangle* t;
  glm::vec3 q;
  float closest_limit2;  // closest's squared padded radius, as point_query's limit2
  float margin, cap;
  ClosestHit best;
  std::vector<std::pair<float, uint32_t>>* out;  // (squared distance, triangle) until the end
};

// What the traversal must still cover once the closest is at distance d: the closest's ties (d) and
// the collecting radius min(d + margin, cap) + margin.
inline float both_radius(float d, float margin, float cap) {
  return padded(std::max(d, std::min(d + margin, cap) + margin));
}

bool both_query(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<BothState*>(args->userPtr);
  const uint32_t prim = args->primID;
  const TrianglePoint cp = closest_on_prepared(s->q, s->t[prim]);
  const glm::vec3 d = cp.point - s->q;
  const float d2 = glm::dot(d, d);
  const float r = args->query->radius;
  if (d2 <= r * r) s->out->push_back({d2, prim});
  if (!(d2 <= s->closest_limit2)) return false;
  if (d2 < s->best.distance2) {
    s->best = {prim, cp.b1, cp.b2, cp.point, d2};
    const float closest_r = padded(std::sqrt(d2));
    if (closest_r * closest_r < s->closest_limit2) s->closest_limit2 = closest_r * closest_r;
    const float nr = both_radius(std::sqrt(d2), s->margin, s->cap);
    if (nr < r) {
      args->query->radius = nr;
      return true;
    }
  } else if (d2 == s->best.distance2 && prim < s->best.triangle) {
    s->best = {prim, cp.b1, cp.b2, cp.point, d2};
  }
  return false;
}

}  // namespace

struct TriangleBvh::Impl {
  RTCScene scene = nullptr;
  RTCGeometry geom = nullptr;
  Usage usage = Usage::Static;
  HugePageVector<glm::vec3> vertices;  // one extra element: Embree reads 16 bytes at the last vertex
  HugePageVector<glm::uvec3> triangles;
  HugePageVector<PreparedTriangle> prepared;  // what the query callbacks read: one line per triangle
  size_t nv = 0, nt = 0;
  const char* prefetch_base = nullptr;
  size_t prefetch_stride = 0;

  ~Impl() { release(); }
  void prepare() {
    prepared.resize(nt);
    for (size_t i = 0; i < nt; ++i) {
      const glm::uvec3 t = triangles[i];
      prepared[i] = prepare_triangle(vertices[t.x], vertices[t.y], vertices[t.z]);
    }
  }
  void release() {
    if (scene) rtcReleaseScene(scene);
    scene = nullptr;
    geom = nullptr;
  }
};

TriangleBvh::TriangleBvh() : impl_(std::make_unique<Impl>()) {}
TriangleBvh::~TriangleBvh() = default;
TriangleBvh::TriangleBvh(TriangleBvh&&) noexcept = default;
TriangleBvh& TriangleBvh::operator=(TriangleBvh&&) noexcept = default;

void TriangleBvh::build(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        Usage usage) {
  Impl& m = *impl_;
  m.release();
  const size_t nv = positions.size();
  for (const glm::uvec3& t : triangles)
    if (t.x >= nv || t.y >= nv || t.z >= nv)
      throw std::invalid_argument("triangle index out of range of " + std::to_string(nv) + " vertices");
  m.usage = usage;
  m.nv = nv;
  m.nt = triangles.size();
  m.vertices.assign(positions.begin(), positions.end());
  m.vertices.push_back(glm::vec3(0.f));
  m.triangles.assign(triangles.begin(), triangles.end());
  m.triangles.push_back(glm::uvec3(0));
  m.prepare();

  m.scene = rtcNewScene(device());
  check_device("rtcNewScene");
  if (usage == Usage::Dynamic) {
    rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_LOW);
  }
  if (m.nt > 0) {
    m.geom = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(m.geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m.vertices.data(), 0,
                               sizeof(glm::vec3), nv);
    rtcSetSharedGeometryBuffer(m.geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.triangles.data(), 0,
                               sizeof(glm::uvec3), m.nt);
    if (usage == Usage::Dynamic) rtcSetGeometryBuildQuality(m.geom, RTC_BUILD_QUALITY_REFIT);
    rtcCommitGeometry(m.geom);
    rtcAttachGeometry(m.scene, m.geom);
    rtcReleaseGeometry(m.geom);  // the scene holds it
  }
  rtcCommitScene(m.scene);
  check_device("BVH build");
}

void TriangleBvh::update(std::span<const glm::vec3> positions) {
  Impl& m = *impl_;
  if (positions.size() != m.nv)
    throw std::invalid_argument("BVH update with " + std::to_string(positions.size()) +
                                " vertices, built with " + std::to_string(m.nv));
  if (!m.geom) return;
  std::memcpy(m.vertices.data(), positions.data(), m.nv * sizeof(glm::vec3));
  m.prepare();
  rtcUpdateGeometryBuffer(m.geom, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(m.geom);
  rtcCommitScene(m.scene);
  check_device("BVH refit");
}

bool TriangleBvh::closest(const glm::vec3& q, float radius, ClosestHit& hit) const {
  const Impl& m = *impl_;
  hit = ClosestHit{};
  if (!m.geom || !(radius >= 0.f)) return false;
  const float r = padded(radius);
  QueryState s{m.prepared.data(), q, r * r, ClosestHit{}, m.prefetch_base, m.prefetch_stride};
  RTCPointQuery query;
  query.x = q.x, query.y = q.y, query.z = q.z, query.time = 0.f, query.radius = r;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(m.scene, &query, &ctx, point_query, &s);
  hit = s.best;
  return hit.found();
}

void TriangleBvh::collect(const glm::vec3& q, float radius,
                          std::vector<std::pair<float, uint32_t>>& out) const {
  const Impl& m = *impl_;
  if (!m.geom || !(radius >= 0.f)) return;
  const float r = padded(radius);
  CollectState s{m.prepared.data(), q, r * r, &out};
  RTCPointQuery query;
  query.x = q.x, query.y = q.y, query.z = q.z, query.time = 0.f, query.radius = r;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(m.scene, &query, &ctx, collect_query, &s);
}

bool TriangleBvh::closest_and_collect(const glm::vec3& q, float radius, float margin, float cap,
                                      ClosestHit& hit, std::vector<std::pair<float, uint32_t>>& out) const {
  const Impl& m = *impl_;
  hit = ClosestHit{};
  if (!m.geom || !(radius >= 0.f)) return false;
  const float r = padded(radius);
  const size_t first = out.size();
  BothState s{m.prepared.data(), q, r * r, margin, cap, ClosestHit{}, &out};
  RTCPointQuery query;
  query.x = q.x, query.y = q.y, query.z = q.z, query.time = 0.f;
  query.radius = both_radius(r, margin, cap);  // the closest may lie up to r away
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(m.scene, &query, &ctx, both_query, &s);
  hit = s.best;
  if (!hit.found()) {
    out.resize(first);
    return false;
  }
  // collect's radius and test, from the closest's distance.
  const float rc = padded(std::min(std::sqrt(hit.distance2) + margin, cap) + margin);
  size_t kept = first;
  for (size_t k = first; k < out.size(); ++k)
    if (out[k].first <= rc * rc) out[kept++] = {std::sqrt(out[k].first), out[k].second};
  out.resize(kept);
  return true;
}

bool TriangleBvh::segment_blocked(const glm::vec3& a, const glm::vec3& b, float trim) const {
  const Impl& m = *impl_;
  if (!m.geom) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay ray;
  ray.org_x = a.x, ray.org_y = a.y, ray.org_z = a.z;
  ray.dir_x = b.x - a.x, ray.dir_y = b.y - a.y, ray.dir_z = b.z - a.z;
  ray.tnear = trim, ray.tfar = 1.f - trim;
  if (!(ray.tnear < ray.tfar)) return false;
  ray.time = 0.f, ray.mask = 0xFFFFFFFFu, ray.id = 0, ray.flags = 0;
  rtcOccluded1(m.scene, &ctx, &ray);
  return ray.tfar < 0.f;  // Embree sets tfar to -inf on a hit
}

void TriangleBvh::set_prefetch(const void* base, size_t stride) {
  impl_->prefetch_base = static_cast<const char*>(base);
  impl_->prefetch_stride = stride;
}

size_t TriangleBvh::vertex_count() const { return impl_->nv; }
size_t TriangleBvh::triangle_count() const { return impl_->nt; }
const glm::vec3* TriangleBvh::vertices() const { return impl_->vertices.data(); }
const glm::uvec3* TriangleBvh::triangles() const { return impl_->triangles.data(); }
const PreparedTriangle* TriangleBvh::prepared() const { return impl_->prepared.data(); }

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
