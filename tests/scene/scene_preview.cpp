// Developer tool (not a test): a top-down PNG of where builtin:pendulum's arm comes within a
// threshold of the plate, found by brute force (the plate is the plane y = 0 over [-10, 10]^2, so
// the distance of a point above it is its height). For eyeballing the set-up:
//   scene_preview OUT.png [subdivisions=27] [noise_deg=30] [threshold=1.5] [frames=256] [seed=0] [substeps=1]
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scene/builtin_pendulum.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"

using namespace texgraph::scene;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(
        stderr,
        "usage: scene_preview OUT.png [subdivisions] [noise_deg] [threshold] [frames] [seed] [substeps]\n");
    return 1;
  }
  LoadOptions lo;
  lo.subdivisions = argc > 2 ? std::atoi(argv[2]) : 27;
  lo.noise_amplitude_deg = argc > 3 ? std::atof(argv[3]) : 30.0;
  const double threshold = argc > 4 ? std::atof(argv[4]) : 1.5;
  lo.frame_count = argc > 5 ? std::atoi(argv[5]) : 256;
  lo.seed = argc > 6 ? uint64_t(std::atoll(argv[6])) : 0;
  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = lo.frame_count;
  s.substeps = argc > 7 ? std::atoi(argv[7]) : 1;
  auto samples = LazySamples::create(load_scene("builtin:pendulum", lo), s);
  const PendulumGeometry g;
  const int W = 512;
  std::vector<unsigned char> img(size_t(W) * W * 3, 40);
  auto plot = [&](double u, double v, unsigned char r, unsigned char gg, unsigned char b) {
    const int x = int(u * W), y = int((1 - v) * W);
    if (x < 0 || y < 0 || x >= W || y >= W) return;
    unsigned char* p = &img[(size_t(y) * W + size_t(x)) * 3];
    p[0] = r, p[1] = gg, p[2] = b;
  };
  // The geometric arc of the arm's lower-end centre (no noise), in blue.
  for (int i = 0; i <= 2000; ++i) {
    const double a = -M_PI + 2 * M_PI * i / 2000;
    const double x = g.pivot_x - g.end_radius() * std::sin(a), z = g.pivot_z - g.end_radius() * std::cos(a);
    const auto uv = g.uv_of(x, z);
    plot(uv.x, uv.y, 60, 60, 160);
  }
  size_t contacts = 0;
  std::vector<glm::vec3> P, V;
  for (size_t t = 0; t < samples->times().size(); ++t) {
    samples->scratcher_points(0, t, P, V);
    for (const auto& p : P)
      if (std::abs(p.y) <= threshold && std::abs(p.x) <= 10 && std::abs(p.z) <= 10) {
        const auto uv = g.uv_of(p.x, p.z);
        plot(uv.x, uv.y, 255, 200, 40);
        ++contacts;
      }
  }
  const auto c = g.pivot_uv();
  plot(c.x, c.y, 255, 255, 255);
  auto out = OIIO::ImageOutput::create(argv[1]);
  OIIO::ImageSpec spec(W, W, 3, OIIO::TypeDesc::UINT8);
  if (!out || !out->open(argv[1], spec) || !out->write_image(OIIO::TypeDesc::UINT8, img.data())) return 2;
  out->close();
  std::printf("%zu contacts over %zu times, %zu points\n", contacts, samples->times().size(),
              samples->point_count(0));
  return 0;
}
