// Developer tool (not a test): a PNG of a generated UV layout, each chart filled in its own colour
// with its outline in white, optionally over a map made on that layout (to see the maps land on the
// charts). The mesh is one of the test surfaces or a scratchee of a scene file:
//   uv_layout_preview OUT.png cube|cylinder|sphere|torus|gear [size=1024]
//   uv_layout_preview OUT.png SCENE SCRATCHER SCRATCHEE [under=MAP.png] [size=1024]
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "scene/lazy_samples.h"
#include "scene/scene_load.h"
#include "scene/uv_generate.h"
#include "uv_test_meshes.h"

using namespace texgraph::scene;

namespace {

struct Canvas {
  int size;
  std::vector<float> rgb;
  explicit Canvas(int s) : size(s), rgb(size_t(s) * size_t(s) * 3, 0.08f) {}
  float* at(int x, int y) { return &rgb[(size_t(size - 1 - y) * size_t(size) + size_t(x)) * 3]; }  // V up
};

glm::vec3 chart_colour(uint32_t c) {  // golden-ratio hues, mid saturation
  const double h = std::fmod(0.13 + 0.618034 * c, 1.0) * 6;
  const double f = h - std::floor(h);
  const float v = 0.75f, s = 0.55f, p = v * (1 - s), q = float(v * (1 - s * f)),
              t = float(v * (1 - s * (1 - f)));
  switch (int(h)) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

void fill(Canvas& c, glm::vec2 a, glm::vec2 b, glm::vec2 d, glm::vec3 colour, float alpha) {
  const float S = float(c.size);
  a *= S, b *= S, d *= S;
  const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, d.x})))),
            x1 = std::min(c.size - 1, int(std::max({a.x, b.x, d.x})));
  const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, d.y})))),
            y1 = std::min(c.size - 1, int(std::max({a.y, b.y, d.y})));
  auto e = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 p(x + 0.5f, y + 0.5f);
      if (e(a, b, p) >= 0 && e(b, d, p) >= 0 && e(d, a, p) >= 0) {
        float* px = c.at(x, y);
        for (int k = 0; k < 3; ++k) px[k] = px[k] * (1 - alpha) + colour[k] * alpha;
      }
    }
}

void line(Canvas& c, glm::vec2 a, glm::vec2 b) {
  const float S = float(c.size);
  const int n = int(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) * S)) + 1;
  for (int i = 0; i <= n; ++i) {
    const glm::vec2 p = (a + (b - a) * (float(i) / float(n))) * S;
    const int x = std::clamp(int(p.x), 0, c.size - 1), y = std::clamp(int(p.y), 0, c.size - 1);
    float* px = c.at(x, y);
    px[0] = px[1] = px[2] = 1.f;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: uv_layout_preview OUT.png cube|cylinder|sphere|torus|gear [size=N]\n"
                 "       uv_layout_preview OUT.png SCENE SCRATCHER SCRATCHEE [under=MAP.png] [size=N]\n");
    return 1;
  }
  std::map<std::string, std::string> opt = {{"size", "1024"}};
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const size_t eq = s.find('=');
    if (eq != std::string::npos && (s.substr(0, eq) == "size" || s.substr(0, eq) == "under"))
      opt[s.substr(0, eq)] = s.substr(eq + 1);
    else
      pos.push_back(s);
  }
  std::vector<glm::vec2> uv;
  std::vector<glm::uvec3> tris;
  std::vector<uint32_t> chart;
  const std::map<std::string, uvtest::Mesh (*)()> shapes = {
      {"cube", [] { return uvtest::cube(8); }},
      {"cylinder", [] { return uvtest::cylinder(64, 16, 8); }},
      {"sphere", [] { return uvtest::sphere(64, 32); }},
      {"torus", [] { return uvtest::torus(96, 32); }},
      {"gear", [] { return uvtest::gear(24, 40, 6, 7); }}};
  if (pos.size() == 2 && shapes.count(pos[1])) {
    const uvtest::Mesh m = shapes.at(pos[1])();
    GeneratedUvs g = generate_uvs(m.positions, m.triangles);
    uv = g.uv, tris = g.triangles, chart = g.chart;
  } else if (pos.size() == 4) {
    SampleSettings s;
    s.scratcher = {pos[2]};
    s.scratchee = {pos[3]};
    s.last_frame = 1;
    s.uv_set = "generate";
    auto samples = LazySamples::create(load_scene(pos[1], {}), s);
    const auto& mesh = samples->scratchee_mesh(0);
    uv = mesh.uv_sets[size_t(samples->scratchee_uv_set(0))];
    tris = mesh.triangles;
  } else {
    std::fprintf(stderr, "uv_layout_preview: unknown shape or wrong argument count\n");
    return 1;
  }

  Canvas c(std::atoi(opt["size"].c_str()));
  if (opt.count("under")) {
    auto in = OIIO::ImageInput::open(opt["under"]);
    if (!in) return std::fprintf(stderr, "cannot read %s\n", opt["under"].c_str()), 1;
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data());
    for (int y = 0; y < c.size; ++y)
      for (int x = 0; x < c.size; ++x) {
        const size_t sx = size_t(x * spec.width / c.size), sy = size_t(y * spec.height / c.size);
        const float* s = &px[(sy * size_t(spec.width) + sx) * size_t(spec.nchannels)];
        float* d = &c.rgb[(size_t(y) * size_t(c.size) + size_t(x)) * 3];  // both top row first
        for (int k = 0; k < 3; ++k) d[k] = s[std::min(k, spec.nchannels - 1)];
      }
  } else {
    for (size_t t = 0; t < tris.size(); ++t)
      fill(c, uv[tris[t].x], uv[tris[t].y], uv[tris[t].z], chart_colour(chart.empty() ? 0 : chart[t]), 1.f);
  }
  // Outlines: edges used by one triangle of the layout (vertex pairs, so seams show on both sides).
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const glm::uvec3& t : tris)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (const auto& [e, n] : uses)
    if (n == 1) line(c, uv[e.first], uv[e.second]);

  auto out = OIIO::ImageOutput::create(pos[0]);
  OIIO::ImageSpec spec(c.size, c.size, 3, OIIO::TypeDesc::UINT8);
  if (!out || !out->open(pos[0], spec) || !out->write_image(OIIO::TypeDesc::FLOAT, c.rgb.data()) ||
      !out->close())
    return std::fprintf(stderr, "cannot write %s\n", pos[0].c_str()), 1;
  return 0;
}
