#include "image_bench_data.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "image/noise.h"
#include "image/parallel.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace bench {

Contacts pendulum_contacts(size_t n, uint64_t seed) {
  Contacts c;
  c.uv.resize(n);
  c.direction.resize(n);
  c.previous.resize(n);
  const size_t stroke = 2000;
  imaging::parallel_chunks(n, stroke, 0, [&](size_t s, size_t lo, size_t hi) {
    imaging::noise::Rng r(imaging::noise::hash(seed, int64_t(s)));
    const double radius = 0.3 + 0.08 * r.next(), cx = 0.5 + 0.02 * (r.next() - 0.5), cy = 0.9;
    const double phase = r.next() * 6.28;
    double wobble = 0;
    for (size_t i = lo; i < hi; ++i) {
      const double t = double(i - lo) / double(stroke);
      const double a = 1.1 * std::sin(6.2831853 * t + phase);
      wobble += 0.0004 * (r.next() - 0.5);
      const double rr = radius + wobble;
      c.uv[i] = {float(cx + rr * std::sin(a)), float(cy - rr * std::cos(a))};
      const double da = std::cos(6.2831853 * t + phase);
      c.direction[i] = {float(std::cos(a) * (da >= 0 ? 1 : -1)), float(std::sin(a) * (da >= 0 ? 1 : -1))};
      c.previous[i] = i == lo ? -1 : int32_t(i - 1);
    }
  });
  return c;
}

UvLayout grid_layout() {
  UvLayout l;
  const int k = 6;
  const float cell = 1.f / k, gap = 0.15f * cell;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const float u0 = i * cell + gap / 2, u1 = (i + 1) * cell - gap / 2;
      const float v0 = j * cell + gap / 2, v1 = (j + 1) * cell - gap / 2;
      const uint32_t b = uint32_t(l.uv.size());
      l.uv.insert(l.uv.end(), {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}});
      l.triangles.push_back({b, b + 1, b + 2});
      l.triangles.push_back({b, b + 2, b + 3});
      l.island.push_back(uint32_t(j * k + i));
      l.island.push_back(uint32_t(j * k + i));
    }
  return l;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double sys_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec);
}

double rss_mib() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

}  // namespace bench
TEXGRAPH_END_NAMESPACE  // namespace texgraph
