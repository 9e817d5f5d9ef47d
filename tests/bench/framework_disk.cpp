// A 64 MiB image served from the persistent cache (Cache::disk_load: read, checksum, decode) against
// a plain read() of a 64 MiB file. Both are warm: dropping the page cache needs root. The ratio is
// printed at the end of the run.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "texgraph/cache.h"
#include "texgraph/image.h"

namespace {

constexpr int kSide = 4096;  // 4096 x 4096 x 1 float = 64 MiB
constexpr size_t kBytes = size_t(kSide) * kSide * sizeof(float);

struct DiskFixture {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("texgraph-bench-disk-" + std::to_string(::getpid()));
  texgraph::Hash128 key{0xbe7c, 0x64};
  std::unique_ptr<texgraph::Cache> cache;
  std::filesystem::path plain;

  DiskFixture() {
    std::filesystem::create_directories(dir);
    texgraph::CacheOptions o;
    o.disk_dir = dir / "cache";
    cache = std::make_unique<texgraph::Cache>(o);
    texgraph::ImageBuffer b(kSide, kSide, 1);
    for (size_t i = 0; i < b.pixels.size(); ++i) b.pixels[i] = float(i % 65521) * 0.5f;
    if (!cache->disk_store(key, texgraph::Image(std::move(b), texgraph::ImageRole::Data)))
      throw std::runtime_error("cannot store the benchmark entry");
    plain = dir / "plain.bin";
    std::string bytes(kBytes, '\x5a');
    std::ofstream(plain, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  ~DiskFixture() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

DiskFixture& fixture() {
  static DiskFixture f;
  return f;
}

void BM_DiskLoad64MiB(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    auto v = f.cache->disk_load(f.key);
    if (!v) state.SkipWithError("entry did not load");
    benchmark::DoNotOptimize(v);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kBytes));
}

// The baseline: open, read() into a fresh (uninitialised) buffer, close.
void BM_PlainRead64MiB(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    std::unique_ptr<char[]> buf(new char[kBytes]);
    int fd = ::open(f.plain.c_str(), O_RDONLY);
    size_t got = 0;
    while (got < kBytes) {
      ssize_t r = ::read(fd, buf.get() + got, kBytes - got);
      if (r <= 0) break;
      got += size_t(r);
    }
    ::close(fd);
    if (got != kBytes) state.SkipWithError("short read");
    benchmark::DoNotOptimize(buf.get());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kBytes));
}

// Where disk_load's time goes: the checksum over the payload alone.
void BM_Checksum64MiB(benchmark::State& state) {
  std::unique_ptr<char[]> buf(new char[kBytes]);
  std::memset(buf.get(), 0x33, kBytes);
  for (auto _ : state) benchmark::DoNotOptimize(texgraph::hash_bytes(buf.get(), kBytes));
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kBytes));
}

BENCHMARK(BM_PlainRead64MiB)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DiskLoad64MiB)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Checksum64MiB)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
