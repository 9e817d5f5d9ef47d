#include "image/normal_map.h"

#include <cmath>
#include <stdexcept>

#include "image/buffer.h"
#include "image/parallel.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer normal_from_height(const ImageBuffer& h, float strength, NormalMethod method,
                               NormalConvention convention, Edge edge, int threads) {
  if (h.channels < 1) throw std::invalid_argument("height image has no channels");
  const int W = h.width, H = h.height, C = h.channels;
  ImageBuffer dst = make_buffer(W, H, 3);
  const float green = convention == NormalConvention::DirectX ? -1.f : 1.f;
  auto sample = [&](int x, int y) -> float {
    const int xx = edge_index(x, W, edge), yy = edge_index(y, H, edge);
    if (xx < 0 || yy < 0) return 0.f;
    return h.pixels[(size_t(yy) * size_t(W) + size_t(xx)) * size_t(C)];
  };
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const bool interior_y = y > 0 && y < H - 1;
          const float* up = h.pixels.data() + size_t(std::max(y - 1, 0)) * size_t(W) * size_t(C);
          const float* mid = h.pixels.data() + size_t(y) * size_t(W) * size_t(C);
          const float* dn = h.pixels.data() + size_t(std::min(y + 1, H - 1)) * size_t(W) * size_t(C);
          float* out = dst.pixels.data() + size_t(y) * size_t(W) * 3;
          for (int x = 0; x < W; ++x) {
            float dx, dy;  // dy: towards the top of the image (+V)
            if (interior_y && x > 0 && x < W - 1) {
              auto at = [&](const float* row, int xx) { return row[size_t(xx) * size_t(C)]; };
              if (method == NormalMethod::Central) {
                dx = 0.5f * (at(mid, x + 1) - at(mid, x - 1));
                dy = 0.5f * (at(up, x) - at(dn, x));
              } else {
                dx = ((at(up, x + 1) - at(up, x - 1)) + 2.f * (at(mid, x + 1) - at(mid, x - 1)) +
                      (at(dn, x + 1) - at(dn, x - 1))) *
                     0.125f;
                dy = ((at(up, x - 1) - at(dn, x - 1)) + 2.f * (at(up, x) - at(dn, x)) +
                      (at(up, x + 1) - at(dn, x + 1))) *
                     0.125f;
              }
            } else if (method == NormalMethod::Central) {
              dx = 0.5f * (sample(x + 1, y) - sample(x - 1, y));
              dy = 0.5f * (sample(x, y - 1) - sample(x, y + 1));
            } else {
              dx = ((sample(x + 1, y - 1) - sample(x - 1, y - 1)) +
                    2.f * (sample(x + 1, y) - sample(x - 1, y)) +
                    (sample(x + 1, y + 1) - sample(x - 1, y + 1))) *
                   0.125f;
              dy = ((sample(x - 1, y - 1) - sample(x - 1, y + 1)) +
                    2.f * (sample(x, y - 1) - sample(x, y + 1)) +
                    (sample(x + 1, y - 1) - sample(x + 1, y + 1))) *
                   0.125f;
            }
            const float nx = -strength * dx, ny = -strength * dy;
            const float inv = 1.f / std::sqrt(nx * nx + ny * ny + 1.f);
            out[3 * x] = nx * inv * 0.5f + 0.5f;
            out[3 * x + 1] = green * ny * inv * 0.5f + 0.5f;
            out[3 * x + 2] = inv * 0.5f + 0.5f;
          }
        }
      },
      32);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
