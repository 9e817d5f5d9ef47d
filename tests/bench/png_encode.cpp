// bench_png_encode: speed against size of the PNG encoder's settings on the default graph's maps.
//
//   bench_png_encode OUT_DIR [repeats]     OUT_DIR: a --out folder of graphs/scratch_default.json
//
// For albedo (sRGB RGB), normal (RGB), overlay (sRGB RGB) and heatmap (sRGB RGBA) it encodes each
// setting `repeats` times on one thread and prints the median processor time and the size, each as a
// ratio against zlib's default strategy at level 1 after the up filter, measured in the same run. The
// encoder's defaults (PngEncodeOptions) are the row marked "used".
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "image/png_writer.h"

namespace {

using texgraph::ImageBuffer;
using namespace texgraph::imaging;

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Setting {
  const char* name;
  PngEncodeOptions o;
};

PngEncodeOptions opt(int level, PngFilter f, PngStrategy s) {
  PngEncodeOptions o;
  o.level = level;
  o.filter = f;
  o.strategy = s;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_png_encode OUT_DIR [repeats]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::vector<Setting> settings = {
      {"level 1, up", opt(1, PngFilter::Up, PngStrategy::Default)},
      {"level 1, sub", opt(1, PngFilter::Sub, PngStrategy::Default)},
      {"level 1, none", opt(1, PngFilter::None, PngStrategy::Default)},
      {"level 1, paeth", opt(1, PngFilter::Paeth, PngStrategy::Default)},
      {"level 1, up, rle (used)", opt(1, PngFilter::Up, PngStrategy::Rle)},
      {"level 1, sub, rle", opt(1, PngFilter::Sub, PngStrategy::Rle)},
      {"level 1, paeth, rle", opt(1, PngFilter::Paeth, PngStrategy::Rle)},
      {"level 1, up, huffman", opt(1, PngFilter::Up, PngStrategy::Huffman)},
      {"level 1, sub, huffman", opt(1, PngFilter::Sub, PngStrategy::Huffman)},
      {"level 3, up", opt(3, PngFilter::Up, PngStrategy::Default)},
      {"level 6, up (libpng's)", opt(6, PngFilter::Up, PngStrategy::Default)},
      {"level 0, none (stored)", opt(0, PngFilter::None, PngStrategy::Default)},
  };
  std::printf("%-24s", "setting");
  const char* maps[] = {"albedo.png", "normal.png", "overlay.png", "heatmap.png"};
  for (const char* m : maps) std::printf(" | %-27s", m);
  std::printf(" | %-17s\n%-24s", "all four", "");
  for (size_t i = 0; i < 5; ++i) std::printf(" | %8s %6s %5s %5s", "cpu ms", "KiB", "time", "size");
  std::printf("\n");
  std::vector<ImageBuffer> images;
  std::vector<bool> srgb;
  for (const char* m : maps) {
    ReadOptions r;
    r.role = RoleChoice::Auto;
    texgraph::Image img = read_image_file((dir / m).string(), r, 1);
    srgb.push_back(img.role == texgraph::ImageRole::Color);
    images.push_back(std::move(img.first()));
  }
  std::vector<double> base_t(images.size() + 1), base_b(images.size() + 1);
  for (const Setting& s : settings) {
    std::printf("%-24s", s.name);
    double all_t = 0, all_b = 0;
    for (size_t i = 0; i <= images.size(); ++i) {
      double med = all_t, bytes = all_b;
      if (i < images.size()) {
        PngEncodeOptions o = s.o;
        o.srgb = srgb[i];
        std::vector<double> t;
        for (int r = 0; r < repeats; ++r) {
          const double t0 = cpu_now();
          bytes = double(encode_png(images[i], o, 1).size());
          t.push_back(cpu_now() - t0);
        }
        std::sort(t.begin(), t.end());
        med = t[t.size() / 2];
        all_t += med, all_b += bytes;
      }
      if (&s == &settings[0]) base_t[i] = med, base_b[i] = bytes;
      std::printf(" | %8.1f %6.0f %5.2f %5.2f", 1e3 * med, bytes / 1024, med / base_t[i], bytes / base_b[i]);
    }
    std::printf("\n");
  }
  return 0;
}
