// Developer tool (not a test): a PNG of where a built-in scene's arm comes within a threshold of
// its scratchee, found by brute force in UV space. builtin:pendulum: the plate is the plane y = 0
// over [-10, 10]^2 (distance = height), drawn top-down. builtin:robot: the body is the open
// cylinder r = 3, 0 <= y <= 8 (distance = |radius - 3| beside it), drawn unrolled (u around, v up).
//   scene_preview OUT.png [scene=pendulum|robot] [sub=27] [noise=30] [threshold=1.5] [frames=256]
//                 [seed=0] [substeps=1]
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "scene/builtin_pendulum.h"
#include "scene/builtin_robot.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"

using namespace texgraph::scene;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: scene_preview OUT.png [scene=pendulum|robot] [sub=N] [noise=DEG] [threshold=T] "
                 "[frames=N] [seed=N] [substeps=N]\n");
    return 1;
  }
  std::map<std::string, std::string> a = {{"scene", "pendulum"}, {"sub", "27"},     {"noise", "30"},
                                          {"threshold", "1.5"},  {"frames", "256"}, {"seed", "0"},
                                          {"substeps", "1"}};
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    const size_t eq = s.find('=');
    if (eq != std::string::npos) a[s.substr(0, eq)] = s.substr(eq + 1);
  }
  const bool robot = a["scene"] == "robot";
  LoadOptions lo;
  lo.subdivisions = std::atoi(a["sub"].c_str());
  lo.noise_amplitude_deg = std::atof(a["noise"].c_str());
  lo.frame_count = std::atoi(a["frames"].c_str());
  lo.seed = uint64_t(std::atoll(a["seed"].c_str()));
  const double threshold = std::atof(a["threshold"].c_str());
  SampleSettings s;
  s.scratchee = {robot ? "body" : "plate"};
  s.first_frame = 1;
  s.last_frame = lo.frame_count;
  s.substeps = std::atoi(a["substeps"].c_str());
  auto samples = LazySamples::create(load_scene(robot ? "builtin:robot" : "builtin:pendulum", lo), s);
  const int W = 512;
  std::vector<unsigned char> img(size_t(W) * W * 3, 40);
  auto plot = [&](double u, double v, unsigned char r, unsigned char g, unsigned char b) {
    const int x = int(u * W), y = int((1 - v) * W);
    if (x < 0 || y < 0 || x >= W || y >= W) return;
    unsigned char* p = &img[(size_t(y) * W + size_t(x)) * 3];
    p[0] = r, p[1] = g, p[2] = b;
  };
  const PendulumGeometry pg;
  const RobotGeometry rg;
  if (!robot)
    for (int i = 0; i <= 2000; ++i) {  // the arm end's geometric circle, blue
      const double ang = -M_PI + 2 * M_PI * i / 2000;
      const auto uv = pg.uv_of(pg.pivot_x - pg.end_radius() * std::sin(ang),
                               pg.pivot_z - pg.end_radius() * std::cos(ang));
      plot(uv.x, uv.y, 60, 60, 160);
    }
  else
    for (int i = 0; i < W; ++i) plot(double(i) / W, rg.contact_height() / rg.body_height, 60, 60, 160);
  size_t contacts = 0;
  std::vector<glm::vec3> P, V;
  for (size_t t = 0; t < samples->times().size(); ++t) {
    samples->scratcher_points(0, t, P, V);
    for (const auto& p : P) {
      double u, v, d;
      if (robot) {
        const double r = std::hypot(p.x, p.z);
        if (p.y < 0 || p.y > rg.body_height) continue;
        d = std::abs(r - rg.body_radius);
        double ang = std::atan2(-p.z, p.x);
        if (ang < 0) ang += 2 * M_PI;
        u = ang / (2 * M_PI), v = p.y / rg.body_height;
      } else {
        if (std::abs(p.x) > 10 || std::abs(p.z) > 10) continue;
        d = std::abs(p.y);
        const auto uv = pg.uv_of(p.x, p.z);
        u = uv.x, v = uv.y;
      }
      if (d > threshold) continue;
      plot(u, v, 255, 200, 40);
      ++contacts;
    }
  }
  auto out = OIIO::ImageOutput::create(argv[1]);
  OIIO::ImageSpec spec(W, W, 3, OIIO::TypeDesc::UINT8);
  if (!out || !out->open(argv[1], spec) || !out->write_image(OIIO::TypeDesc::UINT8, img.data())) return 2;
  out->close();
  std::printf("%zu contacts over %zu times, %zu points\n", contacts, samples->times().size(),
              samples->point_count(0));
  return 0;
}
