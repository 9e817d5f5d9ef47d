// The shipped texel-space graph (graphs/scratch_texels.json) against the point-sampled default graph on
// the same pendulum: a texel bake tests the scratcher's whole surface, so every texel a surface sample
// reaches is covered, a texel counts at most once per sampled frame, and counts are whole numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "e2e_support.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace e2e {
namespace {

const ImageBuffer& hist_of(Evaluator& ev, const std::string& graph, const Settings& settings) {
  Graph g = Graph::load_file(graphs_dir() + "/" + graph);
  for (auto& [k, v] : settings) g.set(k, v);
  g.set_outputs({"hist"});
  static std::vector<std::shared_ptr<const Image>> keep;  // the buffers outlive the call
  auto r = ev.evaluate(g.resolve("/nonexistent-out-dir-never-written"), EvalOptions{});
  keep.push_back(std::dynamic_pointer_cast<const Image>(r.value("hist", "image")));
  return keep.back()->first();
}

TEST(TexelGraph, CoversEveryTexelThatSurfaceSamplesReachCountingOncePerFrame) {
  constexpr int kFrames = 64, kRes = 256;
  Evaluator ev(memory_only());
  const Settings s = {{"frames", ParamValue::array({1, kFrames})},
                      {"resolution", ParamValue::array({kRes, kRes})}};
  const ImageBuffer& texels = hist_of(ev, "scratch_texels.json", s);
  const ImageBuffer& points = hist_of(ev, "scratch_default.json", s);
  ASSERT_EQ(texels.width, kRes);
  ASSERT_EQ(points.width, kRes);

  size_t covered = 0, point_texels = 0, reached = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      const float n = texels.at(x, y);
      EXPECT_EQ(n, std::floor(n)) << x << "," << y;
      EXPECT_LE(n, float(kFrames)) << x << "," << y;  // one texel, one contact per sampled frame at most
      covered += n > 0.f;
      if (!(points.at(x, y) > 0.f)) continue;
      ++point_texels;
      // A sample's contact lies anywhere in its texel, the texel bake tests the centre: one texel of slack.
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int xx = std::clamp(x + dx, 0, kRes - 1), yy = std::clamp(y + dy, 0, kRes - 1);
          near = texels.at(xx, yy) > 0.f;
        }
      reached += near;
    }
  ASSERT_GT(point_texels, 500u);
  EXPECT_EQ(reached, point_texels) << reached << " of " << point_texels << " point-sampled texels covered";
  // The whole surface reaches farther than points on it: the texel map is at least as large.
  EXPECT_GE(covered, point_texels);
}

}  // namespace
}  // namespace e2e
TEXGRAPH_END_NAMESPACE  // namespace texgraph
