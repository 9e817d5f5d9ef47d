// First touch of a fresh 32 MiB array: std::allocator (4 KiB pages, one fault each) against
// HugePageAllocator (2 MiB pages), and a second write to the same array as the floor. Each iteration
// allocates, writes every byte once, and frees, as a node producing a large output does.
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>

#include "texgraph/huge_page_allocator.h"

namespace {

constexpr size_t kBytes = size_t(32) << 20;

template <class Alloc>
void BM_FirstTouch(benchmark::State& state) {
  Alloc a;
  for (auto _ : state) {
    char* p = a.allocate(kBytes);
    std::memset(p, 1, kBytes);
    benchmark::DoNotOptimize(p);
    a.deallocate(p, kBytes);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kBytes));
}

void BM_SecondTouch(benchmark::State& state) {
  std::allocator<char> a;
  char* p = a.allocate(kBytes);
  std::memset(p, 0, kBytes);
  for (auto _ : state) {
    std::memset(p, 1, kBytes);
    benchmark::DoNotOptimize(p);
  }
  a.deallocate(p, kBytes);
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kBytes));
}

}  // namespace

BENCHMARK_TEMPLATE(BM_FirstTouch, std::allocator<char>)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_FirstTouch, texgraph::HugePageAllocator<char>)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SecondTouch)->UseRealTime()->Unit(benchmark::kMillisecond);
