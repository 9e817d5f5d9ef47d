// bench_framework's main: the usual Google Benchmark run, then the issue-2 targets and ratios
// computed from this run's own figures.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

// Remembers each benchmark's mean real time per iteration, in milliseconds.
class Recorder : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (auto& r : runs)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred && r.iterations > 0)
        ms[r.benchmark_name()] = r.GetAdjustedRealTime() * to_ms(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  static double to_ms(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond:
        return 1e-6;
      case benchmark::kMicrosecond:
        return 1e-3;
      case benchmark::kMillisecond:
        return 1;
      case benchmark::kSecond:
        return 1e3;
    }
    return 1;
  }
};

void target(const Recorder& r, const std::string& name, double limit_ms) {
  auto it = r.ms.find(name);
  if (it == r.ms.end()) return;
  std::printf("  %-40s %8.3f ms  (target < %g ms: %s)\n", name.c_str(), it->second, limit_ms,
              it->second < limit_ms ? "met" : "MISSED");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Recorder rec;
  benchmark::RunSpecifiedBenchmarks(&rec);
  std::printf("\nissue 2 targets (this run):\n");
  for (const char* threads : {"0", "1"}) {
    target(rec, std::string("BM_ChainEvaluateCold/1000/") + threads, 5.0);
    target(rec, std::string("BM_ChainEvaluateCached/1000/") + threads, 1.0);
  }
  auto load = rec.ms.find("BM_DiskLoad64MiB/real_time"), read = rec.ms.find("BM_PlainRead64MiB/real_time");
  if (load != rec.ms.end() && read != rec.ms.end())
    std::printf(
        "  64 MiB cache entry from disk / plain read() of 64 MiB: %.2fx (%.1f ms vs %.1f ms, both warm)\n",
        load->second / read->second, load->second, read->second);
  benchmark::Shutdown();
  return 0;
}
