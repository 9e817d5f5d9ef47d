// bench_image: the image nodes' kernels at 4K/8K on the machine's cores, with OpenImageIO baselines in
// the same run, and the whole chain for tools/bench/image_vs_oiiotool.sh.
//
//   bench_image [google benchmark flags]   kernels (sizes from TEXGRAPH_BENCH_SIZE, default 4096)
//   bench_image --prepare N DIR             writes DIR/base.png (painted metal) and DIR/counts.exr (10M
//   contacts) bench_image --chain N DIR [--threads T] runs the chain once, prints "step <name> <seconds>"
//   lines,
//                                           "peak_rss_mib <MiB>" and writes DIR/tg_overlay.png,
//                                           DIR/tg_height.png
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "image/box_filter.h"
#include "image/builtin_textures.h"
#include "image/colormap.h"
#include "image/dilate.h"
#include "image/gaussian_filter.h"
#include "image/histogram.h"
#include "image/image_io.h"
#include "image/island_map.h"
#include "image/luminance_contrast.h"
#include "image/normal_map.h"
#include "image/over.h"
#include "image/parallel.h"
#include "image/srgb.h"
#include "image_bench_data.h"

using namespace texgraph;
using namespace texgraph::imaging;
namespace fs = std::filesystem;

namespace {

constexpr size_t kContacts = 10'000'000;

int bench_size() {
  const char* s = std::getenv("TEXGRAPH_BENCH_SIZE");
  return s ? std::atoi(s) : 4096;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Inputs shared by the kernel benchmarks, built once per size.
struct Inputs {
  int n = 0;
  ImageBuffer counts, density, heat, base, overlay, height;
  IslandMap islands;
  std::vector<uint8_t> inside;
  Contacts contacts;
};

const Inputs& inputs() {
  static Inputs in;
  const int n = bench_size();
  if (in.n == n) return in;
  in.n = n;
  in.contacts = bench::pendulum_contacts(kContacts);
  HistogramParams hp;
  hp.width = hp.height = n;
  hp.direction = false;
  in.counts = std::move(histogram(in.contacts, hp).image[0].buffer);
  in.density = box_filter(in.counts, 8, Edge::Clamp);
  in.heat = colormap(in.density, ColormapName::Thesis, normalization({&in.density}, Normalize::Max, 0, 0));
  in.base = painted_metal(n, n);
  in.overlay = over(in.heat, in.base, AlphaMode::Straight);
  in.height = desaturate_contrast(in.overlay, true, LumaSpace::Srgb, 1.5f, 0.5f);
  in.islands = rasterize_islands(bench::grid_layout(), n, n);
  in.inside.resize(in.islands.id.size());
  for (size_t i = 0; i < in.inside.size(); ++i) in.inside[i] = in.islands.id[i] >= 0;
  return in;
}

// OIIO views of our buffers (no copies).
OIIO::ImageBuf view(const ImageBuffer& b) {
  return OIIO::ImageBuf(OIIO::ImageSpec(b.width, b.height, b.channels, OIIO::TypeDesc::FLOAT),
                        const_cast<float*>(b.pixels.data()));
}

void BM_Histogram(benchmark::State& st) {
  const Inputs& in = inputs();
  HistogramParams hp;
  hp.width = hp.height = in.n;
  hp.splat = Splat(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(histogram(in.contacts, hp));
  st.SetItemsProcessed(int64_t(st.iterations()) * int64_t(kContacts));
}
BENCHMARK(BM_Histogram)
    ->Arg(int(Splat::Nearest))
    ->Arg(int(Splat::Bilinear))
    ->Arg(int(Splat::Segment))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

// Radius sweep: flat in the radius.
void BM_BoxFilter(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st) benchmark::DoNotOptimize(box_filter(in.counts, int(st.range(0)), Edge::Clamp));
}
BENCHMARK(BM_BoxFilter)
    ->Arg(1)
    ->Arg(8)
    ->Arg(64)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

void BM_BoxFilterIslands(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st)
    benchmark::DoNotOptimize(box_filter(in.counts, in.islands, int(st.range(0)), Edge::Clamp));
}
BENCHMARK(BM_BoxFilterIslands)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// Baseline: OIIO's separable box blur as oiiotool does it (two 1-D box kernels, ImageBufAlgo::convolve).
void BM_OIIO_BoxSeparable(benchmark::State& st) {
  const Inputs& in = inputs();
  const int w = 2 * int(st.range(0)) + 1;
  const OIIO::ImageBuf src = view(in.counts);
  const OIIO::ImageBuf kx = OIIO::ImageBufAlgo::make_kernel("box", float(w), 1.f);
  const OIIO::ImageBuf ky = OIIO::ImageBufAlgo::make_kernel("box", 1.f, float(w));
  for (auto _ : st) {
    OIIO::ImageBuf a = OIIO::ImageBufAlgo::convolve(src, kx);
    benchmark::DoNotOptimize(OIIO::ImageBufAlgo::convolve(a, ky));
  }
}
BENCHMARK(BM_OIIO_BoxSeparable)
    ->Arg(1)
    ->Arg(8)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

void BM_Gaussian(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st) benchmark::DoNotOptimize(gaussian_filter(in.counts, double(st.range(0)), Edge::Clamp));
}
BENCHMARK(BM_Gaussian)->Arg(2)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void BM_Normalize(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st)
    benchmark::DoNotOptimize(
        normalization({&in.density}, st.range(0) ? Normalize::Percentile : Normalize::Max, 99.5, 0));
}
BENCHMARK(BM_Normalize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

void BM_OIIO_Maxval(benchmark::State& st) {  // oiiotool's {TOP.MAXCOLOR}
  const OIIO::ImageBuf src = view(inputs().density);
  for (auto _ : st) benchmark::DoNotOptimize(OIIO::ImageBufAlgo::computePixelStats(src));
}
BENCHMARK(BM_OIIO_Maxval)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_Colormap(benchmark::State& st) {
  const Inputs& in = inputs();
  const double norm = normalization({&in.density}, Normalize::Max, 0, 0);
  for (auto _ : st) benchmark::DoNotOptimize(colormap(in.density, ColormapName(st.range(0)), norm));
}
BENCHMARK(BM_Colormap)
    ->Arg(int(ColormapName::Thesis))
    ->Arg(int(ColormapName::Viridis))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

void BM_Over(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st) benchmark::DoNotOptimize(over(in.heat, in.base, AlphaMode::Straight));
}
BENCHMARK(BM_Over)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_OverMasked(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st) benchmark::DoNotOptimize(over_masked(in.base, in.base, in.heat, true, 0.2f));
}
BENCHMARK(BM_OverMasked)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_OIIO_Over(benchmark::State& st) {
  const Inputs& in = inputs();
  ImageBuffer base4(in.n, in.n, 4, 1.f);  // OIIO's over wants alpha on both
  OIIO::ImageBuf a = view(in.heat), b = view(base4);
  a.specmod().alpha_channel = 3;
  b.specmod().alpha_channel = 3;
  for (auto _ : st) benchmark::DoNotOptimize(OIIO::ImageBufAlgo::over(a, b));
}
BENCHMARK(BM_OIIO_Over)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_Bump(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st)
    benchmark::DoNotOptimize(
        desaturate_contrast(in.overlay, true, st.range(0) ? LumaSpace::Linear : LumaSpace::Srgb, 1.5f, 0.5f));
}
BENCHMARK(BM_Bump)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_Normal(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st)
    benchmark::DoNotOptimize(
        normal_from_height(in.height, 2.f, NormalMethod(st.range(0)), NormalConvention::OpenGL));
}
BENCHMARK(BM_Normal)
    ->Arg(int(NormalMethod::Central))
    ->Arg(int(NormalMethod::Sobel))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

void BM_Dilate(benchmark::State& st) {
  const Inputs& in = inputs();
  for (auto _ : st) benchmark::DoNotOptimize(dilate(in.overlay, in.inside, int(st.range(0))));
}
BENCHMARK(BM_Dilate)->Arg(16)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void BM_IslandRaster(benchmark::State& st) {
  const int n = bench_size();
  const UvLayout l = bench::grid_layout();
  for (auto _ : st) benchmark::DoNotOptimize(rasterize_islands(l, n, n));
}
BENCHMARK(BM_IslandRaster)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// PNG encode sweep, for the 4K heat map (RGBA, mostly empty) and the overlay (RGB over painted metal):
// texgraph's band-parallel encoder (arg 0 = 0) by deflate level x filter (0 none, 1 sub, 2 up, 4 paeth),
// and OpenImageIO's libpng writer (arg 0 = 1) by level x png:filter (0 adaptive, 16 sub, 32 up).
void BM_PngWrite(benchmark::State& st) {
  const Inputs& in = inputs();
  const bool rgba = st.range(3) != 0;
  const fs::path p =
      fs::temp_directory_path() / (rgba ? "texgraph_bench_heat.png" : "texgraph_bench_overlay.png");
  WriteOptions o;
  o.png_encoder = st.range(0) ? WriteOptions::PngEncoder::Oiio : WriteOptions::PngEncoder::Texgraph;
  o.compression = int(st.range(1));
  o.png_filter = int(st.range(2));
  WrittenFile f;
  for (auto _ : st) f = write_buffer(rgba ? in.heat : in.overlay, ImageRole::Color, p.string(), o);
  st.counters["MB"] = double(f.size) / 1e6;
  fs::remove(p);
}
BENCHMARK(BM_PngWrite)
    ->ArgsProduct({{0}, {1, 3, 6}, {0, 1, 2, 4}, {0, 1}})
    ->ArgsProduct({{1}, {1, 6}, {0, 16, 32}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

// The quantization alone (float linear -> 8-bit sRGB), to separate it from the encoder.
void BM_QuantizeSrgb8(benchmark::State& st) {
  const Inputs& in = inputs();
  std::vector<uint8_t> out(in.overlay.pixels.size());
  for (auto _ : st) {
    parallel_ranges(0, int64_t(out.size()), 0, 1 << 16, [&](int64_t a, int64_t b) {
      for (int64_t i = a; i < b; ++i) out[size_t(i)] = linear_to_srgb8(in.overlay.pixels[size_t(i)]);
    });
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_QuantizeSrgb8)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// ---- chain mode ---------------------------------------------------------------------------------

int prepare(int n, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path base = dir / "base.png", counts = dir / "counts.exr";
  if (!fs::exists(base)) write_buffer(painted_metal(n, n), ImageRole::Color, base.string());
  if (!fs::exists(counts)) {
    const Contacts c = bench::pendulum_contacts(kContacts);
    HistogramParams hp;
    hp.width = hp.height = n;
    hp.direction = false;
    WriteOptions o;
    o.bits = Bits::Float;
    write_buffer(histogram(c, hp).image[0].buffer, ImageRole::Data, counts.string(), o);
  }
  return 0;
}

int chain(int n, const fs::path& dir) {
  struct Step {
    const char* name;
    double s, cpu, sys, rss_after, peak_after;
  };
  std::vector<Step> steps;
  auto timed = [&](const char* name, const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = bench::cpu_seconds(), s0 = bench::sys_seconds();
    f();
    steps.push_back({name, seconds_since(t0), bench::cpu_seconds() - c0, bench::sys_seconds() - s0,
                     bench::rss_mib(), bench::peak_rss_mib()});
  };
  // Freed after the histogram, as an evaluator frees a value once its consumers have run.
  Contacts contacts = bench::pendulum_contacts(kContacts);
  contacts.previous.clear();
  contacts.previous.shrink_to_fit();
  const UvLayout layout = bench::grid_layout();
  ImageBuffer base, density, heat, overlay, height, normal, padded;
  std::vector<ImageTile> hist, dir_map;
  timed("read", [&] { base = std::move(read_image_file((dir / "base.png").string()).first()); });
  if (base.width != n) {
    std::fprintf(stderr, "base.png is %dx%d, expected %d (run --prepare)\n", base.width, base.height, n);
    return 1;
  }
  timed("histogram", [&] {
    HistogramParams hp;
    hp.width = hp.height = n;
    HistogramResult r = histogram(contacts, hp);
    hist = std::move(r.image);
    dir_map = std::move(r.direction);
  });
  contacts = Contacts();
  dir_map.clear();
  timed("blur_r8", [&] { density = box_filter(hist[0].buffer, 8, Edge::Clamp); });
  timed("blur_r64", [&] { benchmark::DoNotOptimize(box_filter(hist[0].buffer, 64, Edge::Clamp)); });
  hist.clear();
  double norm = 0;
  timed("normalize", [&] { norm = normalization({&density}, Normalize::Max, 0, 0); });
  timed("colormap", [&] { heat = colormap(density, ColormapName::Thesis, norm); });
  density = {};
  timed("over", [&] { overlay = over(heat, base, AlphaMode::Straight); });
  heat = {};
  base = {};
  timed("desaturate_contrast",
        [&] { height = desaturate_contrast(overlay, true, LumaSpace::Srgb, 1.5f, 0.5f); });
  timed("normal",
        [&] { normal = normal_from_height(height, 2.f, NormalMethod::Sobel, NormalConvention::OpenGL); });
  normal = {};
  timed("dilate", [&] {
    std::vector<uint8_t> inside;
    {
      const IslandMap m = rasterize_islands(layout, n, n);
      inside.resize(m.id.size());
      for (size_t i = 0; i < inside.size(); ++i) inside[i] = m.id[i] >= 0;
    }
    padded = dilate(overlay, inside, 16);
  });
  padded = {};
  timed("png_write", [&] {
    WriteOptions o8;
    o8.bits = Bits::U8;  // as oiiotool -d uint8
    write_buffer(overlay, ImageRole::Color, (dir / "tg_overlay.png").string(), o8);
    write_buffer(height, ImageRole::Data, (dir / "tg_height.png").string(), o8);
  });
  double total = 0, compute = 0;
  for (const Step& s : steps) {
    std::printf("step %s %.4f cpu %.4f sys %.4f rss_mib %.0f peak_mib %.0f\n", s.name, s.s, s.cpu, s.sys,
                s.rss_after, s.peak_after);
    total += s.s;
    const std::string nm = s.name;
    if (nm != "read" && nm != "png_write") compute += s.s;
  }
  std::printf("compute_total %.4f\ntotal %.4f\npeak_rss_mib %.0f\n", compute, total, bench::peak_rss_mib());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--threads") threads = std::atoi(argv[i + 1]);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  if (threads > 0) OIIO::attribute("threads", threads);
  if (argc >= 4 && (std::string(argv[1]) == "--prepare" || std::string(argv[1]) == "--chain")) {
    const int n = std::atoi(argv[2]);
    const fs::path dir = argv[3];
    return std::string(argv[1]) == "--prepare" ? prepare(n, dir) : chain(n, dir);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
