// SpatialOrder: a permutation, deterministic, non-finite points first, and consecutive points close.
#include "proximity/query_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>
#include <random>

using texgraph::proximity::SpatialOrder;

namespace {

std::vector<glm::vec3> random_box(size_t n, glm::vec3 size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<glm::vec3> p(n);
  for (auto& q : p) q = glm::vec3(u(rng), u(rng), u(rng)) * size;
  return p;
}

bool is_permutation(std::span<const uint32_t> order, size_t n) {
  std::vector<uint32_t> sorted(order.begin(), order.end()), iota(n);
  std::sort(sorted.begin(), sorted.end());
  std::iota(iota.begin(), iota.end(), 0u);
  return sorted == iota;
}

// Mean distance between consecutive points in the given order.
double mean_step(const std::vector<glm::vec3>& p, std::span<const uint32_t> order) {
  double sum = 0.0;
  for (size_t k = 1; k < order.size(); ++k) sum += glm::length(p[order[k]] - p[order[k - 1]]);
  return sum / double(order.size() - 1);
}

}  // namespace

TEST(SpatialOrder, IsAPermutationThatShortensStepsInBoxesSlabsAndLines) {
  // A cube, a thin slab (the plate benchmark's shape) and a line: each grid cell is cubic, so a
  // flat box is not cut into slivers across its thin axis.
  const glm::vec3 shapes[] = {{10, 10, 10}, {100, 100, 3}, {50, 0, 0}};
  for (const glm::vec3& size : shapes) {
    const auto p = random_box(20000, size, 3);
    SpatialOrder order;
    const auto o = order(p);
    ASSERT_FALSE(order.identity());
    ASSERT_TRUE(is_permutation(o, p.size()));
    std::vector<uint32_t> input(p.size());
    std::iota(input.begin(), input.end(), 0u);
    // Random points in input order step about the box's size; in cells of ~16 points, far less.
    EXPECT_LT(mean_step(p, o), 0.25 * mean_step(p, input)) << size.x << "x" << size.y << "x" << size.z;
  }
}

TEST(SpatialOrder, DeterministicAndStableWithinACell) {
  auto p = random_box(3000, {5, 5, 5}, 4);
  SpatialOrder a, b;
  const std::vector<uint32_t> first(a(p).begin(), a(p).end());
  EXPECT_EQ(first, std::vector<uint32_t>(b(p).begin(), b(p).end()));
  // All points in one place: one cell, so index order.
  std::vector<glm::vec3> same(1000, glm::vec3(1, 2, 3));
  const auto o = a(same);
  for (uint32_t k = 0; k < o.size(); ++k) ASSERT_EQ(o[k], k);
}

TEST(SpatialOrder, NonFinitePointsComeFirstInIndexOrder) {
  auto p = random_box(1000, {4, 4, 4}, 5);
  p[10].x = NAN, p[500].y = INFINITY, p[999].z = -INFINITY;
  SpatialOrder order;
  const auto o = order(p);
  ASSERT_TRUE(is_permutation(o, p.size()));
  EXPECT_EQ(o[0], 10u);
  EXPECT_EQ(o[1], 500u);
  EXPECT_EQ(o[2], 999u);
  // The finite points still get cells from their own bounding box, not an infinite one.
  std::vector<uint32_t> rest(o.begin() + 3, o.end());
  std::vector<glm::vec3> finite;
  for (uint32_t i : rest) finite.push_back(p[i]);
  std::vector<uint32_t> seq(finite.size());
  std::iota(seq.begin(), seq.end(), 0u);
  std::vector<uint32_t> input;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (i != 10 && i != 500 && i != 999) input.push_back(i);
  EXPECT_LT(mean_step(finite, seq), 0.5 * mean_step(p, input));
}

TEST(SpatialOrder, SmallSetsKeepTheirOrder) {
  const auto p = random_box(SpatialOrder::kMinPoints - 1, {3, 3, 3}, 6);
  SpatialOrder order;
  const auto o = order(p);
  EXPECT_TRUE(order.identity());
  for (uint32_t k = 0; k < o.size(); ++k) ASSERT_EQ(o[k], k);
  EXPECT_TRUE(order({}).empty());
}
