// The same graph gives byte-identical outputs whatever the thread count; surface sampling makes the map
// independent of how finely the scratcher is tessellated, vertex sampling does not (thesis figure 4.3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "e2e_support.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace e2e {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Determinism, DefaultGraphOutputsAreByteIdenticalForAnyThreadCount) {
  fs::path tmp = fs::temp_directory_path() / ("texgraph-e2e-det-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  for (int threads : {1, 2}) {
    std::string cmd = std::string(TEXGRAPH_GRAPHRUN) + " " + graphs_dir() +
                      "/scratch_default.json --no-cache -q" + " --set resolution=[512,512] --threads " +
                      std::to_string(threads) + " --out " + (tmp / std::to_string(threads)).string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const char* files[] = {"counts.exr", "density.exr", "heatmap.png", "overlay.png",
                         "albedo.png", "height.png",  "normal.png"};
  for (const char* f : files) {
    std::string a = slurp(tmp / "1" / f), b = slurp(tmp / "2" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between 1 and 2 threads";
  }
  fs::remove_all(tmp);
}

// Total-variation distance between two maps normalised to sum 1: 0 = same distribution, 1 = disjoint.
double tv_distance(const ImageBuffer& a, const ImageBuffer& b) {
  double sa = 0, sb = 0, d = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) sa += a.pixels[i], sb += b.pixels[i];
  for (size_t i = 0; i < a.pixels.size(); ++i) d += std::fabs(a.pixels[i] / sa - b.pixels[i] / sb);
  return d / 2;
}

const ImageBuffer& density(Evaluator& ev, const char* sampling, int subdivisions) {
  static std::map<std::string, std::shared_ptr<const Image>> keep;
  auto r = run_default(ev,
                       {{"scene.noise_amplitude", 0.0},
                        {"scene.subdivisions", subdivisions},
                        {"sampling", sampling},
                        {"resolution", ParamValue::array({256, 256})},
                        {"smooth.radius", 4},
                        {"smooth.radius_uv", 0.0}},
                       {"smooth"});
  auto img = std::dynamic_pointer_cast<const Image>(r.value("smooth"));
  keep[std::string(sampling) + std::to_string(subdivisions)] = img;
  return img->first();
}

TEST(TessellationIndependence, SurfaceSamplingMatchesAcrossSubdivisionsVertexSamplingDoesNot) {
  Evaluator ev(memory_only());
  // 0 = the thesis' 8-vertex prism, 27 = its 226-vertex subdivision.
  double surface = tv_distance(density(ev, "surface", 0), density(ev, "surface", 27));
  double vertices = tv_distance(density(ev, "vertices", 0), density(ev, "vertices", 27));
  RecordProperty("tv_surface", std::to_string(surface));
  RecordProperty("tv_vertices", std::to_string(vertices));
  std::printf("total-variation distance 8 vs 226 vertices: surface sampling %.4f, vertex sampling %.4f\n",
              surface, vertices);
  EXPECT_LT(surface, 0.15);
  EXPECT_GT(vertices, 2 * surface);
}

}  // namespace
}  // namespace e2e
TEXGRAPH_END_NAMESPACE  // namespace texgraph
