#include "image/builtin_textures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "image/buffer.h"
#include "image/noise.h"
#include "image/parallel.h"
#include "image/scratch_pattern.h"
#include "image/srgb.h"
#include "texgraph/builtin_source.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

struct Rgb {
  float r, g, b;
};
Rgb mix(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
Rgb scale(Rgb a, float k) { return {a.r * k, a.g * k, a.b * k}; }

}  // namespace

ImageBuffer painted_metal(int W, int H, uint32_t seed, int threads) {
  if (W <= 0 || H <= 0) throw std::invalid_argument("resolution must be positive");
  ImageBuffer b = make_buffer(W, H, 3);
  // Display (sRGB) colours.
  const Rgb paint{0.22f, 0.33f, 0.43f}, paint_alt{0.25f, 0.34f, 0.40f};
  const Rgb primer{0.58f, 0.56f, 0.52f}, steel{0.47f, 0.47f, 0.49f}, rust{0.36f, 0.22f, 0.13f};
  using noise::fbm;
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float v = 1.f - (float(y) + 0.5f) / float(H);
          for (int x = 0; x < W; ++x) {
            const float u = (float(x) + 0.5f) / float(W);
            // Paint: two slightly different tones mottled at a large scale, orange-peel grain, streaks.
            const float mottle = fbm(seed, u, v, 4, 4, 4);
            Rgb c = mix(paint, paint_alt, smoothstep(-0.4f, 0.4f, mottle));
            const float peel = fbm(seed + 11u, u, v, 128, 128, 2);
            const float streak = fbm(seed + 23u, u, v, 32, 2, 3);  // stretched along V: drips and wipe marks
            c = scale(c, 1.f + 0.09f * mottle + 0.025f * peel - 0.05f * smoothstep(0.1f, 0.6f, streak));
            // Chips: where a fractal field peaks, the paint is gone: a ring of primer around bare steel.
            const float chip = fbm(seed + 37u, u, v, 8, 8, 5) + 0.3f * fbm(seed + 41u, u, v, 64, 64, 2);
            const float rim = smoothstep(0.40f, 0.43f, chip), core = smoothstep(0.46f, 0.50f, chip);
            if (rim > 0.f) {
              const float grit = 1.f + 0.12f * fbm(seed + 53u, u, v, 256, 256, 2);
              Rgb metal = scale(steel, grit);
              metal = mix(metal, rust, 0.6f * smoothstep(0.1f, 0.5f, fbm(seed + 61u, u, v, 32, 32, 3)));
              const Rgb under = mix(scale(primer, 1.f + 0.05f * peel), metal, core);
              c = mix(scale(c, 0.8f), under, rim);  // the paint edge is slightly darker (shadowed lip)
            }
            float* o = &b.at(x, y, 0);
            o[0] = srgb_to_linear(std::clamp(c.r, 0.f, 1.f));
            o[1] = srgb_to_linear(std::clamp(c.g, 0.f, 1.f));
            o[2] = srgb_to_linear(std::clamp(c.b, 0.f, 1.f));
          }
        }
      },
      8);
  return b;
}

std::vector<std::string> builtin_texture_names() { return {"painted_metal", "blue", "procedural"}; }

int builtin_texture_floats(const std::string& name) {
  if (name == "painted_metal" || name == "blue") return 3;
  if (name == "procedural") return 5;  // scratch_pattern's RGBA colour and its height
  return 4;
}

Image builtin_texture(const std::string& name, int W, int H, int threads) {
  if (W <= 0 || H <= 0) throw std::invalid_argument("resolution must be positive");
  if (name == "painted_metal") return Image(painted_metal(W, H, 7, threads), ImageRole::Color);
  if (name == "blue") {
    ImageBuffer b = make_buffer(W, H, 3);
    for (size_t i = 0; i < b.pixels.size(); i += 3) b.pixels[i + 2] = 1.f;  // sRGB 255 is linear 1
    return Image(std::move(b), ImageRole::Color);
  }
  if (name == "procedural") {
    ScratchParams p;
    p.width = W;
    p.height = H;
    return Image(scratch_pattern(p, nullptr, threads).color, ImageRole::Color);
  }
  std::string known;
  for (const auto& n : builtin_texture_names()) known += (known.empty() ? "" : ", ") + builtin_source(n);
  throw std::invalid_argument("unknown builtin texture '" + builtin_source(name) + "' (known: " + known +
                              ")");
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
