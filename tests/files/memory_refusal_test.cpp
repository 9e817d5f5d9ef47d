// Refusals before allocation (graphrun --max-memory, EvalOptions::max_memory_bytes): a node whose
// working set would pass the budget stops with exit 3 and one line naming the node, the params that
// drive the size and the estimate, and nothing is written. Estimates are hand-derived from the sizes:
// a texel is 28 bytes, a histogram texel 60 bytes (three 16-byte sums and their three floats), a contact
// 60 bytes.
#include <gtest/gtest.h>

#include <algorithm>

#include "graphrun_support.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

size_t files_under(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

size_t error_lines(const std::string& output) {
  size_t n = 0;
  for (size_t at = output.find("error:"); at != std::string::npos; at = output.find("error:", at + 1)) ++n;
  return n;
}

void expect_has(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "missing \"" << part << "\" in\n" << text;
}

TEST(MemoryRefusal, TexelBakeAboveTheBudgetIsRefusedNamingResolution) {
  TempDir dir("memory-texels");
  const fs::path out = dir / "out";
  // 2048 x 2048 texels x 28 bytes = 112.0 MiB of texels (one UDIM tile) > 100 MiB; the 2048 x 2048 RGBA
  // images of the other nodes (64 MiB) fit.
  const CommandResult r = run_graphrun(
      dir.path(), "scratch_texels.json --no-cache -q --set resolution=[2048,2048] --max-memory 100M --out " +
                      out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  expect_has(r.output, "node 'contacts' param 'resolution'");
  expect_has(r.output,
             "proximity.texels would need 112.0 MiB for the texels of resolution 2048x2048 x 1 UDIM tile(s)");
  expect_has(r.output, "lower 'resolution', or raise --max-memory (budget 100.0 MiB)");
  EXPECT_EQ(error_lines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  EXPECT_EQ(files_under(out), 0u) << r.output;
}

TEST(MemoryRefusal, TexelSumsAboveTheBudgetAreRefusedNamingResolutionAndThreads) {
  TempDir dir("memory-texel-sums");
  const fs::path out = dir / "out";
  // The per-texel sums for wear with direction: a least distance and a count (8 bytes) and three 16-byte
  // sums per texel, per thread: 2 x 2048 x 2048 x 56 bytes = 448.0 MiB > 400 MiB. The texel list
  // (112.0 MiB) and the histogram's tiles (2048 x 2048 x (60 + 16) bytes = 304.0 MiB) fit.
  const CommandResult r = run_graphrun(
      dir.path(),
      "scratch_texels.json --no-cache -q --threads 2 --set resolution=[2048,2048] --set hist.weight=wear "
      "--set hist.direction=true --max-memory 400M --out " +
          out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  // The bake runs as the histogram sums it: the line is the histogram's, but it names the bake's node
  // and the params that drive the size (the bake's resolution and --threads), not the histogram's.
  expect_has(r.output, "node 'hist': proximity.texels (node 'contacts') would need 448.0 MiB");
  EXPECT_EQ(r.output.find("param 'resolution'"), std::string::npos) << r.output;
  expect_has(
      r.output,
      "for per-texel sums of 4194304 texels ('contacts.resolution' 2048x2048) x 2 thread(s) (--threads)");
  expect_has(r.output, "lower 'contacts.resolution' or --threads, or raise --max-memory (budget 400.0 MiB)");
  EXPECT_EQ(error_lines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  EXPECT_EQ(files_under(out), 0u) << r.output;
}

TEST(MemoryRefusal, HistogramTilesAboveTheBudgetAreRefusedNamingResolution) {
  TempDir dir("memory-histogram");
  const fs::path out = dir / "out";
  // 2048 x 2048 x 60 bytes = 240.0 MiB > 200 MiB; 2048 x 2048 x 4 float images (64 MiB) fit.
  const CommandResult r = run_graphrun(
      dir.path(), "scratch_default.json --no-cache -q --set resolution=[2048,2048] --max-memory 200M --out " +
                      out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  expect_has(r.output, "node 'hist' param 'resolution'");
  expect_has(r.output, "histogram would need 240.0 MiB for 1 UDIM tile(s) at resolution 2048x2048");
  expect_has(r.output, "raise --max-memory (budget 200.0 MiB)");
  EXPECT_EQ(error_lines(r.output), 1u) << r.output;
  EXPECT_EQ(files_under(out), 0u) << r.output;
}

TEST(MemoryRefusal, BuiltinTextureAboveTheBudgetIsRefusedNamingResolution) {
  TempDir dir("memory-builtin");
  const fs::path out = dir / "out";
  // builtin:painted_metal is RGB floats: 8192 x 8192 x 3 x 4 bytes = 768.0 MiB > 700 MiB.
  const CommandResult r = run_graphrun(
      dir.path(),
      "scratch_default.json --no-cache -q --set base.resolution=[8192,8192] --max-memory 700M --out " +
          out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  expect_has(r.output, "node 'base' param 'resolution'");
  expect_has(r.output, "image.read would need 768.0 MiB for a 8192x8192x3 float image");
  expect_has(r.output, "lower 'resolution', or raise --max-memory (budget 700.0 MiB)");
  EXPECT_EQ(error_lines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  EXPECT_EQ(files_under(out), 0u) << r.output;
}

TEST(MemoryRefusal, ScratchPatternAboveTheBudgetIsRefusedNamingResolution) {
  TempDir dir("memory-pattern");
  const fs::path out = dir / "out";
  // Strokes drawn at 8192 x 8192 with units = world: colour, height and world scale, 6 floats a texel
  // (8192^2 x 24 bytes = 1536 MiB), resampled to the 1024 x 1024 base (1024^2 x 20 bytes = 20 MiB):
  // 1556 MiB = 1.5 GiB > 1400 MiB; one 8192 x 8192 x 5 image alone (1280 MiB) would fit.
  const CommandResult r = run_graphrun(
      dir.path(),
      "scratch_default.json --no-cache -q --set scratches.resolution=[8192,8192] --max-memory 1400M --out " +
          out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  expect_has(r.output, "node 'scratches' param 'resolution'");
  expect_has(r.output,
             "pattern.scratches would need 1.5 GiB for strokes drawn at 'resolution' 8192x8192 (6 floats a "
             "texel: colour, height, world scale) and resampled to size_of's 1024x1024 (5 floats a texel)");
  expect_has(r.output, "lower 'resolution', or raise --max-memory (budget 1.4 GiB)");
  EXPECT_EQ(error_lines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  // The refusal comes when the node runs: a writer that does not depend on it may have finished before
  // (counts.exr), but nothing made from the strokes is written.
  for (const char* f : {"albedo.png", "height.png", "normal.png", "model.glb", "uv_layout.glb"})
    EXPECT_FALSE(fs::exists(out / f)) << f << "\n" << r.output;
}

TEST(MemoryRefusal, ContactListAboveTheBudgetIsRefusedThroughTheApi) {
  // The whole contact list (what report.hotspots or an API host reads) is projected from the first
  // chunks and refused before it is reserved.
  TempDir dir("memory-contacts");
  Graph g = Graph::load_file(find_graph_file("scratch_default.json"));
  g.set_outputs({"contacts"});
  auto resolved = g.resolve(dir / "out");
  CacheOptions cache;
  cache.use_disk = false;
  Evaluator ev(cache);
  EvalOptions opt;
  opt.max_memory_bytes = 64 << 10;  // 64 KiB: the default contacts are megabytes
  try {
    ev.evaluate(resolved, opt);
    FAIL() << "evaluated within 64 KiB";
  } catch (const ComputeError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.node(), "contacts");
    EXPECT_EQ(e.param(), "threshold");
    expect_has(m, "proximity.filter would need ");
    expect_has(m, " contacts (projected from ");
    expect_has(m, "lower 'threshold' or the sampled frames, or raise --max-memory (budget 64.0 KiB)");
  }
  // With room, the same evaluation gives the list.
  opt.max_memory_bytes = 0;
  auto r = ev.evaluate(resolved, opt);
  auto c = std::dynamic_pointer_cast<const Contacts>(r.value("contacts"));
  ASSERT_TRUE(c);
  EXPECT_GT(c->size(), 1000u);
}

TEST(MemoryRefusal, MaxMemoryFlagTakesSizesWithUnits) {
  TempDir dir("memory-flag");
  const CommandResult r = run_graphrun(dir.path(), "scratch_default.json --dry-run --max-memory 12X");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const CommandResult ok = run_graphrun(dir.path(), "scratch_default.json --dry-run --max-memory 1536M");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
