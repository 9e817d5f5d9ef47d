// UV islands from shared (position, UV) edges.
#include "proximity/uv_islands.h"

#include <gtest/gtest.h>

#include <map>

#include "test_meshes.h"

using namespace texgraph;

TEST(UvIslands, ConnectedGridIsOneIsland) {
  const TriMesh m = test::grid_plate(4, 3, 4.f, 3.f);
  const auto island = proximity::uv_islands(m, 0);
  ASSERT_EQ(island.size(), m.triangles.size());
  for (uint32_t i : island) EXPECT_EQ(i, 0u);
}

TEST(UvIslands, SeamsAndSeparatePartsSplit) {
  // Two plates side by side: they touch in 3D along x = 2, but their UVs there differ (a seam).
  TriMesh m = test::grid_plate(2, 2, 2.f, 2.f, 0.f, {0, 0}, {0.5f, 1});
  test::append_mesh(m, test::grid_plate(2, 2, 2.f, 2.f, 0.f, {0.55f, 0}, {1, 1}, 2.f, 0.f));
  // A third plate far away sharing the second plate's UVs (stacked shell).
  test::append_mesh(m, test::grid_plate(2, 2, 2.f, 2.f, 5.f, {0.55f, 0}, {1, 1}, 2.f, 0.f));
  const auto island = proximity::uv_islands(m, 0);
  for (size_t t = 0; t < 8; ++t) EXPECT_EQ(island[t], 0u);
  for (size_t t = 8; t < 16; ++t) EXPECT_EQ(island[t], 1u);
  for (size_t t = 16; t < 24; ++t) EXPECT_EQ(island[t], 2u);
}

TEST(UvIslands, VerticesSplitOnlyForNormalsStillConnect) {
  // Quad as two triangles with no shared vertex indices but equal positions and UVs on the diagonal.
  TriMesh m;
  m.uv_sets.resize(1);
  const glm::vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k : {0, 1, 2, 0, 2, 3}) m.positions.push_back(p[k]), m.uv_sets[0].push_back(uv[k]);
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const auto island = proximity::uv_islands(m, 0);
  EXPECT_EQ(island[0], island[1]);
  // Touching only at a corner does not connect.
  m.uv_sets[0][5] = {0, 1.5f};
  m.uv_sets[0][4] = {1.5f, 1.5f};
  const auto island2 = proximity::uv_islands(m, 0);
  EXPECT_NE(island2[0], island2[1]);
}

TEST(UvIslands, LayoutCarriesMeshTriangles) {
  const TriMesh m = test::grid_plate(2, 1, 2.f, 1.f);
  const auto layout = proximity::make_uv_layout(m, 0);
  EXPECT_EQ(layout->triangles, m.triangles);
  EXPECT_EQ(layout->uv, m.uv_sets[0]);
  EXPECT_EQ(layout->island.size(), m.triangles.size());
  EXPECT_THROW(proximity::make_uv_layout(m, 1), std::invalid_argument);
}

TEST(TestMeshes, BoxLatticeIsTheThesisPrism) {
  const TriMesh m = test::box_lattice(2, 2, 27, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  EXPECT_EQ(m.positions.size(), 226u);
  // Closed: every undirected edge is used by exactly two triangles, once in each direction.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (auto t : m.triangles)
    for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}]++;
  for (auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
  // Outward: the signed volume is positive (1 x 1 x 4 = 4).
  double vol = 0;
  for (auto t : m.triangles)
    vol += glm::dot(glm::dvec3(m.positions[t.x]),
                    glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z]))) /
           6;
  EXPECT_NEAR(vol, 4.0, 1e-5);
}
