// Contact streams summed into histograms: the sums over any split of the sampled times, merged, are the
// bytes of one pass; a streamed histogram is the histogram of the materialized list; both match a
// brute-force per-texel reference.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <tuple>

#include "image/histogram.h"
#include "proximity/contact_extract.h"
#include "proximity/texel_bake.h"
#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

using imaging::HistogramAccumulator;
using imaging::HistogramParams;
using imaging::HistogramResult;
using imaging::Splat;

// A 1 x 1 x 4 prism swinging over a 20 x 20 plate whose UVs span four UDIM tiles (1001, 1002, 1011,
// 1012), its end 0.3 above the plate: arcs of contacts that cross tiles, with strokes and wear.
std::shared_ptr<test::TestSamples> swinging_prism(size_t frames) {
  auto s = std::make_shared<test::TestSamples>();
  s->scratchee = test::grid_plate(20, 20, 20.f, 20.f, 0.f, {0, 0}, {2, 2}, -10.f, -10.f);
  s->set_times(frames, 24.0);
  const TriMesh prism = test::box_lattice(6, 6, 16, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  s->scratcher_tris = prism.triangles;
  const glm::dvec3 pivot(0.3, 0.2, 4.3);
  for (size_t f = 0; f < frames; ++f) {
    const double t = s->time_list[f];
    const double th = 0.9 * std::sin(2.0 * t), om = 1.8 * std::cos(2.0 * t);
    const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), th, glm::dvec3(0.3, 1, 0));
    std::vector<glm::vec3> p(prism.positions.size()), v(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      const glm::dvec3 r = glm::dvec3(rot * glm::dvec4(glm::dvec3(prism.positions[i]), 1.0));
      p[i] = glm::vec3(pivot + r);
      v[i] = glm::vec3(glm::cross(om * glm::normalize(glm::dvec3(0.3, 1, 0)), r));
    }
    s->points.push_back(std::move(p));
    s->velocities.push_back(std::move(v));
  }
  return s;
}

std::string bytes_of(const HistogramResult& r) {
  std::string out;
  for (const auto* tiles : {&r.image, &r.direction, &r.extremes})
    for (const ImageTile& t : *tiles) {
      out += std::to_string(t.udim) + ":";
      out.append(reinterpret_cast<const char*>(t.buffer.pixels.data()),
                 t.buffer.pixels.size() * sizeof(float));
    }
  return out + "dropped " + std::to_string(r.dropped);
}

HistogramAccumulator accumulate(const ContactStream& s, const HistogramParams& p, size_t t0, size_t t1) {
  HistogramAccumulator acc(p);
  s.stream(t0, t1, [&](const Contacts& chunk, size_t first) { acc.add(chunk, first); });
  return acc;
}

// Sums over `parts` consecutive ranges of the times, each through its binary form (as another process
// would hand it over), merged in range order.
std::string split_bytes(const ContactStream& s, const HistogramParams& p, size_t parts) {
  const size_t n = s.time_count();
  HistogramAccumulator total(p);
  for (size_t k = 0; k < parts; ++k) {
    const size_t t0 = n * k / parts, t1 = n * (k + 1) / parts;
    std::stringstream wire;
    accumulate(s, p, t0, t1).serialize(wire);
    total.merge(HistogramAccumulator::read(wire));
  }
  return bytes_of(total.result());
}

std::vector<HistogramParams> all_params() {
  std::vector<HistogramParams> out;
  for (HistWeight w : {HistWeight::Count, HistWeight::Depth, HistWeight::Wear})
    for (Splat s : {Splat::Nearest, Splat::Bilinear, Splat::Segment}) {
      HistogramParams p;
      p.width = 48, p.height = 40, p.weight = w, p.splat = s;
      out.push_back(p);
    }
  return out;
}

TEST(MergeableSums, FilterSplitsInto1237PartsMergeToTheBytesOfOnePass) {
  auto samples = swinging_prism(45);
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.0f;
  cfg.chunk_times = 4;  // chunk edges fall inside the parts and between them
  auto stream = proximity::filter_contact_stream(samples, cfg).contacts;
  auto all = stream->contacts();
  ASSERT_GT(all->size(), 1000u);
  size_t linked = 0;
  for (int32_t p : all->previous) linked += p >= 0;
  ASSERT_GT(linked, 500u) << "the test needs strokes crossing the split points";
  for (const HistogramParams& p : all_params()) {
    SCOPED_TRACE(testing::Message() << "weight " << int(p.weight) << " splat " << int(p.splat));
    const std::string one = bytes_of(accumulate(*stream, p, 0, stream->time_count()).result());
    EXPECT_EQ(bytes_of(imaging::histogram(*all, p)), one) << "streamed != materialized";
    for (size_t parts : {1, 2, 3, 7}) EXPECT_EQ(split_bytes(*stream, p, parts), one) << parts << " parts";
  }
}

// The list a watch keeps after both histograms streamed is joined from their chunks: the bytes of
// the list collected in one pass, strokes across chunk edges included.
TEST(MergeableSums, TheListJoinedFromStreamedChunksIsTheCollectedList) {
  auto samples = swinging_prism(45);
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.0f;
  cfg.chunk_times = 4;
  std::ostringstream collected, joined;
  proximity::filter_contact_stream(samples, cfg).contacts->contacts()->serialize(collected);
  auto stream = proximity::filter_contact_stream(samples, cfg).contacts;
  HistogramParams p;
  p.width = 64, p.height = 64, p.weight = HistWeight::Wear, p.splat = Splat::Segment;
  const std::string first = bytes_of(accumulate(*stream, p, 0, stream->time_count()).result());
  EXPECT_EQ(bytes_of(accumulate(*stream, p, 0, stream->time_count()).result()), first) << "replayed";
  stream->contacts()->serialize(joined);
  EXPECT_GT(collected.str().size(), 1000u);
  EXPECT_EQ(joined.str(), collected.str());
}

TEST(MergeableSums, TexelSplitsMergeToTheBytesOfOnePass) {
  auto samples = swinging_prism(12);
  proximity::TexelSettings cfg;
  cfg.threshold = 1.0f, cfg.width = 32, cfg.height = 24;
  auto stream = proximity::texel_contact_stream(samples, cfg).contacts;
  ASSERT_GT(stream->contacts()->size(), 300u);
  for (const HistogramParams& p : all_params()) {
    if (p.splat == Splat::Segment) continue;  // texel contacts have no strokes: as nearest
    const std::string one = bytes_of(imaging::histogram(*stream->contacts(), p));
    for (size_t parts : {1, 2, 3, 7}) EXPECT_EQ(split_bytes(*stream, p, parts), one) << parts << " parts";
  }
}

// Sums over `parts` consecutive ranges from the stream's own per-texel sums (texel mode), each through
// its binary form, merged in range order.
std::string split_uv_sum_bytes(const ContactStream& s, const HistogramParams& p, size_t parts) {
  const auto* source = dynamic_cast<const UvSumSource*>(&s);
  if (!source) return "not a UvSumSource";
  const size_t n = s.time_count();
  HistogramAccumulator total(p);
  for (size_t k = 0; k < parts; ++k) {
    HistogramAccumulator acc(p);
    source->uv_sums(n * k / parts, n * (k + 1) / parts, p.weight, p.direction,
                    [&](std::span<const UvSums> batch) { acc.add(batch); }, {});
    std::stringstream wire;
    acc.serialize(wire);
    total.merge(HistogramAccumulator::read(wire));
  }
  return bytes_of(total.result());
}

// Texel mode sums its contacts per texel: the histogram of those sums is the histogram of the contact
// list, byte for byte, for every weight, with and without direction and extremes, a histogram grid
// other than the texel grid, on 1, 2 and 4 threads and over 1, 2, 3 and 7 parts.
TEST(MergeableSums, TexelSumsGiveTheBytesOfTheContactListOnAnyThreadsAndSplit) {
  auto samples = swinging_prism(12);
  proximity::TexelSettings cfg;
  cfg.threshold = 1.0f, cfg.width = 32, cfg.height = 24;
  cfg.chunk_times = 2;  // several chunks per part and per thread
  auto list = proximity::texel_contact_stream(samples, cfg).contacts->contacts();
  ASSERT_GT(list->size(), 300u);
  for (HistogramParams p : all_params()) {
    if (p.splat == Splat::Bilinear) continue;  // not pre-summable: histogram streams the contacts
    for (bool direction : {false, true}) {
      p.direction = direction, p.extremes = true;
      SCOPED_TRACE(testing::Message()
                   << "weight " << int(p.weight) << " splat " << int(p.splat) << " direction " << direction);
      const std::string one = bytes_of(imaging::histogram(*list, p));
      for (int threads : {1, 2, 4}) {
        tbb::task_arena arena(threads);
        arena.execute([&] {
          auto stream = proximity::texel_contact_stream(samples, cfg).contacts;
          for (size_t parts : {1, 2, 3, 7})
            EXPECT_EQ(split_uv_sum_bytes(*stream, p, parts), one)
                << threads << " threads, " << parts << " parts";
        });
      }
    }
  }
}

// The extremes against a plain loop over the contact list: per texel of the histogram grid, the least
// distance and the greatest depth of the contacts in it; +inf and 0 where there is none.
TEST(MergeableSums, TexelExtremesMatchAPerTexelLoopOverTheContacts) {
  auto samples = swinging_prism(12);
  proximity::TexelSettings cfg;
  cfg.threshold = 1.0f, cfg.width = 32, cfg.height = 24;
  auto stream = proximity::texel_contact_stream(samples, cfg).contacts;
  auto list = stream->contacts();
  HistogramParams p;
  p.width = 32, p.height = 24, p.direction = false, p.extremes = true;
  std::map<std::tuple<int, int, int>, std::pair<float, float>> ref;
  for (size_t i = 0; i < list->size(); ++i) {
    const double u = list->uv[i].x, v = list->uv[i].y;
    const int tu = int(std::floor(u)), tv = int(std::floor(v));
    const int x = std::min(int((u - tu) * p.width), p.width - 1);
    const int y = p.height - 1 - std::min(int((v - tv) * p.height), p.height - 1);
    auto [it, fresh] = ref.try_emplace({1001 + tu + 10 * tv, x, y}, list->distance[i], list->depth[i]);
    if (!fresh)
      it->second = {std::min(it->second.first, list->distance[i]),
                    std::max(it->second.second, list->depth[i])};
  }
  const auto* source = dynamic_cast<const UvSumSource*>(stream.get());
  ASSERT_NE(source, nullptr);
  HistogramAccumulator acc(p);
  source->uv_sums(0, stream->time_count(), p.weight, false, [&](std::span<const UvSums> b) { acc.add(b); },
                  {});
  const HistogramResult r = acc.result();
  ASSERT_EQ(r.extremes.size(), r.image.size());
  size_t seen = 0, deep = 0;
  for (const ImageTile& t : r.extremes)
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) {
        const size_t k = size_t(y) * size_t(p.width) + size_t(x);
        const float lo = t.buffer.pixels[2 * k], hi = t.buffer.pixels[2 * k + 1];
        auto it = ref.find({t.udim, x, y});
        if (it == ref.end()) {
          EXPECT_EQ(lo, std::numeric_limits<float>::infinity()) << t.udim << " " << x << "," << y;
          EXPECT_EQ(hi, 0.f);
          continue;
        }
        ++seen;
        deep += hi > 0.5f;
        EXPECT_EQ(lo, it->second.first) << t.udim << " " << x << "," << y;
        EXPECT_EQ(hi, it->second.second) << t.udim << " " << x << "," << y;
        EXPECT_LE(lo, cfg.threshold);
        // depth = threshold - distance (contact_math.h), so the deepest is the nearest.
        EXPECT_EQ(hi, cfg.threshold - lo);
      }
  EXPECT_EQ(seen, ref.size());
  EXPECT_GT(deep, 0u) << "the prism should come within half the threshold somewhere";
}

TEST(MergeableSums, SameBytesOnOneAndTwoThreads) {
  auto samples = swinging_prism(45);
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.0f;
  HistogramParams p;
  p.width = 64, p.height = 64, p.weight = HistWeight::Wear, p.splat = Splat::Segment;
  std::string bytes[2];
  for (int threads : {1, 2}) {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      auto stream = proximity::filter_contact_stream(samples, cfg).contacts;
      bytes[threads - 1] = bytes_of(accumulate(*stream, p, 0, stream->time_count()).result());
    });
  }
  EXPECT_EQ(bytes[0], bytes[1]);
}

// Brute force: each contact's texel by the texel convention (row 0 at the top), summed in long double.
TEST(MergeableSums, StreamedSumsMatchABruteForcePerTexelReference) {
  auto samples = swinging_prism(45);
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.0f;
  auto stream = proximity::filter_contact_stream(samples, cfg).contacts;
  auto all = stream->contacts();
  for (HistWeight w : {HistWeight::Count, HistWeight::Wear}) {
    HistogramParams p;
    p.width = 48, p.height = 40, p.weight = w, p.splat = Splat::Nearest;
    std::map<std::tuple<int, int, int>, long double> ref;
    for (size_t i = 0; i < all->size(); ++i) {
      const double u = all->uv[i].x, v = all->uv[i].y;
      const int tu = int(std::floor(u)), tv = int(std::floor(v));
      const int x = std::min(int((u - tu) * p.width), p.width - 1);
      const int y = p.height - 1 - std::min(int((v - tv) * p.height), p.height - 1);
      ref[{1001 + tu + 10 * tv, x, y}] += w == HistWeight::Count ? 1.0L : (long double)all->wear[i];
    }
    const HistogramResult r = accumulate(*stream, p, 0, stream->time_count()).result();
    size_t nonzero = 0;
    for (const ImageTile& t : r.image)
      for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
          const float got = t.buffer.pixels[size_t(y) * size_t(p.width) + size_t(x)];
          auto it = ref.find({t.udim, x, y});
          const long double want = it == ref.end() ? 0.0L : it->second;
          nonzero += got != 0.f;
          if (w == HistWeight::Count)
            EXPECT_EQ(double(got), double(want)) << t.udim << " " << x << "," << y;
          else
            EXPECT_NEAR(double(got), double(want), 1e-6 * double(want) + 1e-12)
                << t.udim << " " << x << "," << y;
        }
    EXPECT_EQ(nonzero, ref.size());
    EXPECT_GE(r.image.size(), 2u) << "contacts should span several UDIM tiles";
  }
}

TEST(MergeableSums, AccumulationsWithDifferentParamsDoNotMerge) {
  HistogramParams a, b;
  a.width = b.width = 8, a.height = b.height = 8;
  b.weight = HistWeight::Wear;
  HistogramAccumulator x(a), y(b);
  EXPECT_THROW(x.merge(y), std::invalid_argument);
  std::stringstream bad("not an accumulation at all");
  EXPECT_THROW(HistogramAccumulator::read(bad), std::runtime_error);
}

}  // namespace
TEXGRAPH_END_NAMESPACE  // namespace texgraph
