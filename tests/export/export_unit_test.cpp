// The glTF writer's pieces against hand-derived values and the glTF 2.0 specification's byte layout.
#include <gtest/gtest.h>

#include <cstring>

#include "export/gltf_builder.h"
#include "export/pbr_material.h"
#include "export/tangents.h"
#include "export/vertex_wear.h"
#include "texgraph/export.h"
#include "texgraph/json.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {
namespace {

uint32_t u32_at(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | uint8_t(s[at + size_t(k)]);
  return v;
}

// Two triangles of the unit square in z = 0: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1); t0 = 0 1 2, t1 = 0 2 3.
const std::vector<glm::vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<glm::uvec3> kSquareTriangles = {{0, 1, 2}, {0, 2, 3}};

TEST(VertexWear, BarycentricOfPointsOnAndAboveATriangle) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0);
  // (0.75, 0.25) = 0.25 a + 0.5 b + 0.25 c: x = wb + wc = 0.75, y = wc = 0.25.
  for (double z : {0.0, 0.3, -2.0}) {
    const glm::dvec3 w = barycentric({0.75, 0.25, z}, a, b, c);
    EXPECT_NEAR(w.x, 0.25, 1e-12);
    EXPECT_NEAR(w.y, 0.5, 1e-12);
    EXPECT_NEAR(w.z, 0.25, 1e-12);
  }
  // A hair outside the edge a-b (y < 0) clamps onto it.
  const glm::dvec3 w = barycentric({0.5, -1e-9, 0}, a, b, c);
  EXPECT_NEAR(w.x, 0.5, 1e-6);
  EXPECT_NEAR(w.y, 0.5, 1e-6);
  EXPECT_GE(w.z, 0.0);
  EXPECT_NEAR(w.x + w.y + w.z, 1.0, 1e-12);
}

TEST(VertexWear, AccumulatesContactsByBarycentricWeightsHandDerived) {
  // A: on t0 at (0.75, 0.25): weights 0.25, 0.5, 0.25 on vertices 0, 1, 2; depth 0.4, wear 0.2.
  // B: on t1 exactly at vertex 3: weight 1 on vertex 3; depth 1, wear 0.5.
  // C: on t1 at the middle of edge 0-2: 0.5 on vertices 0 and 2; depth 0.2, wear 0.
  std::vector<ContactOnTriangle> c = {
      {0, barycentric({0.75, 0.25, 0}, kSquare[0], kSquare[1], kSquare[2]), 0.4f, 0.2f},
      {1, barycentric({0, 1, 0}, kSquare[0], kSquare[2], kSquare[3]), 1.0f, 0.5f},
      {1, barycentric({0.5, 0.5, 0}, kSquare[0], kSquare[2], kSquare[3]), 0.2f, 0.0f},
  };
  const VertexWear w = accumulate_vertex_wear(4, kSquareTriangles, c);
  // contacts: v0 = 0.25 + 0.5, v1 = 0.5, v2 = 0.25 + 0.5, v3 = 1 (total 3 = the number of contacts)
  const float contacts[4] = {0.75f, 0.5f, 0.75f, 1.0f};
  // depth: v0 = 0.25 x 0.4 + 0.5 x 0.2, v1 = 0.5 x 0.4, v2 = as v0, v3 = 1
  const float depth[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  // wear: v0 = 0.25 x 0.2, v1 = 0.5 x 0.2, v2 = 0.25 x 0.2, v3 = 0.5
  const float wear[4] = {0.05f, 0.1f, 0.05f, 0.5f};
  for (int v = 0; v < 4; ++v) {
    EXPECT_NEAR(w.contacts[size_t(v)], contacts[v], 1e-6) << v;
    EXPECT_NEAR(w.depth[size_t(v)], depth[v], 1e-6) << v;
    EXPECT_NEAR(w.wear[size_t(v)], wear[v], 1e-6) << v;
  }
}

TEST(VertexWear, RefusesContactsOnMissingTriangles) {
  EXPECT_THROW(accumulate_vertex_wear(4, kSquareTriangles, {{7, {1, 0, 0}, 1.f, 1.f}}),
               std::invalid_argument);
}

TEST(VertexWear, WeldsExactlyEqualPositions) {
  size_t n = 0;
  const auto id = weld_by_position({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 1e-7f}}, n);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(id, (std::vector<uint32_t>{0, 1, 0, 2}));
}

TEST(GltfBuilder, GlbHasTheSpecifiedHeaderAndPaddedChunks) {
  Builder b("test");
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  b.add_floats(p, 3, 3);
  const uint8_t odd[3] = {1, 2, 3};
  b.add_buffer_view(odd, 3);
  const std::string glb = b.glb();
  // glTF 2.0 section 4.4: magic "glTF", version 2, total length; then chunks of length, type, data.
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(u32_at(glb, 4), 2u);
  EXPECT_EQ(u32_at(glb, 8), glb.size());
  const uint32_t json_len = u32_at(glb, 12);
  EXPECT_EQ(glb.substr(16, 4), "JSON");
  EXPECT_EQ(json_len % 4, 0u);
  const auto doc = json::parse(glb.substr(20, json_len));
  const size_t bin_at = 20 + json_len;
  const uint32_t bin_len = u32_at(glb, bin_at);
  EXPECT_EQ(std::memcmp(glb.data() + bin_at + 4, "BIN\0", 4), 0);
  EXPECT_EQ(bin_len % 4, 0u);
  EXPECT_EQ(bin_at + 8 + bin_len, glb.size());
  // 36 bytes of floats, then the 3 bytes: the buffer's byteLength is the unpadded 39.
  EXPECT_EQ(doc["buffers"][0]["byteLength"], 39);
  EXPECT_EQ(doc["bufferViews"][1]["byteOffset"], 36);
  EXPECT_EQ(doc["accessors"][0]["min"], json({0.0, 0.0, 0.0}));
  EXPECT_EQ(doc["accessors"][0]["max"], json({1.0, 1.0, 0.0}));
  EXPECT_EQ(doc["asset"]["version"], "2.0");
}

TEST(GltfBuilder, IndicesUseUnsignedShortBelowTheRestartValue) {
  Builder b("test");
  b.add_indices({0, 1, 65534});
  b.add_indices({0, 1, 65535});  // 65535 is unsigned short's primitive restart: needs unsigned int
  EXPECT_EQ(b.doc()["accessors"][0]["componentType"], 5123);
  EXPECT_EQ(b.doc()["accessors"][1]["componentType"], 5125);
  EXPECT_EQ(b.doc()["accessors"][1]["max"], json({65535}));
  const float nan[1] = {std::numeric_limits<float>::quiet_NaN()};
  EXPECT_THROW(b.add_floats(nan, 1, 1), std::invalid_argument);
}

TEST(PbrMaterial, PacksOcclusionRoughnessMetallicIntoRGB) {
  ImageBuffer rough(2, 1, 1), metal(2, 1, 1);
  rough.at(0, 0) = 0.25f, rough.at(1, 0) = 0.75f;
  metal.at(0, 0) = 1.0f, metal.at(1, 0) = 0.0f;
  const ImageBuffer orm = pack_orm(nullptr, &rough, &metal, 1.f, 0.5f, 0.f);
  ASSERT_EQ(orm.channels, 3);
  EXPECT_EQ(orm.at(0, 0, 0), 1.f);  // no occlusion map: unoccluded
  EXPECT_EQ(orm.at(0, 0, 1), 0.25f);
  EXPECT_EQ(orm.at(1, 0, 1), 0.75f);
  EXPECT_EQ(orm.at(0, 0, 2), 1.f);
  EXPECT_EQ(orm.at(1, 0, 2), 0.f);
  ImageBuffer small(1, 1, 1);
  try {
    pack_orm(nullptr, &rough, &small, 1.f, 0.5f, 0.f);
    FAIL() << "sizes differ";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("metallic", 0), 0u) << e.what();
  }
}

TEST(Tangents, FollowUAndSignFollowsVUpTheImage) {
  // The square in z = 0 with u = x, v = y (V up): tangent +X; cross(+Z, +X) = +Y = dP/dv, so w = +1.
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  const std::vector<glm::vec3> n(4, glm::vec3(0, 0, 1));
  const auto t = vertex_tangents(kSquare, n, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, idx);
  for (const auto& v : t) {
    EXPECT_NEAR(v.x, 1.f, 1e-6);
    EXPECT_NEAR(v.y, 0.f, 1e-6);
    EXPECT_EQ(v.w, 1.f);
  }
  // Mirrored in V (v = 1 - y): dP/dv = -Y, so the bitangent sign flips.
  const auto m = vertex_tangents(kSquare, n, {{0, 1}, {1, 1}, {1, 0}, {0, 0}}, idx);
  for (const auto& v : m) EXPECT_EQ(v.w, -1.f);
  const auto normals = vertex_normals(kSquare, idx);
  for (const auto& v : normals) EXPECT_NEAR(v.z, 1.f, 1e-6);
}

}  // namespace
}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
