// UV islands from shared (position, UV) edges.
#include "proximity/uv_islands.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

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

// Brute force: two triangles are adjacent when both hold the two ends of an edge, ends being corners
// that match in position and UV bit for bit and differ from each other (a collapsed edge joins nothing);
// islands are the connected components, numbered in order of their first triangle.
static std::vector<uint32_t> islands_by_brute_force(const TriMesh& m) {
  const auto& uv = m.uv_sets[0];
  auto same = [&](uint32_t a, uint32_t b) { return m.positions[a] == m.positions[b] && uv[a] == uv[b]; };
  const size_t nt = m.triangles.size();
  auto holds = [&](size_t t, uint32_t v) {
    return same(m.triangles[t][0], v) || same(m.triangles[t][1], v) || same(m.triangles[t][2], v);
  };
  auto shares_edge = [&](size_t s, size_t t) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = m.triangles[s][i], b = m.triangles[s][(i + 1) % 3];
      if (!same(a, b) && holds(t, a) && holds(t, b)) return true;
    }
    return false;
  };
  std::vector<uint32_t> island(nt, UINT32_MAX);
  uint32_t next = 0;
  for (size_t seed = 0; seed < nt; ++seed) {
    if (island[seed] != UINT32_MAX) continue;
    std::vector<size_t> stack{seed};
    island[seed] = next;
    while (!stack.empty()) {
      const size_t s = stack.back();
      stack.pop_back();
      for (size_t t = 0; t < nt; ++t)
        if (island[t] == UINT32_MAX && shares_edge(s, t)) island[t] = next, stack.push_back(t);
    }
    ++next;
  }
  return island;
}

TEST(UvIslands, MatchBruteForceOnRandomMeshesWithDuplicatedVertices) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    // A small pool of distinct (position, UV) corners, each stored as several vertices: triangles
    // drawn from it share edges often, through different vertex indices.
    const int pool = 6 + trial % 10;
    std::uniform_int_distribution<int> pick(0, pool - 1);
    TriMesh m;
    m.uv_sets.resize(1);
    for (int copy = 0; copy < 3; ++copy)
      for (int k = 0; k < pool; ++k) {
        m.positions.push_back({float(k), float(k * k % 7), 0.f});
        m.uv_sets[0].push_back(
            {float(k % 3) * 0.25f, copy == 2 && k % 4 == 0 ? 0.9f : 0.1f});  // some UV seams
      }
    const int tris = 10 + trial * 3;
    for (int t = 0; t < tris; ++t) {
      auto vertex = [&] { return uint32_t(pick(rng) + pool * (rng() % 3)); };
      m.triangles.push_back(
          {vertex(), vertex(), vertex()});  // may be degenerate: collapsed edges join nothing
    }
    EXPECT_EQ(proximity::uv_islands(m, 0), islands_by_brute_force(m)) << "trial " << trial;
  }
}
