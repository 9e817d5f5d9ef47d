// The ceilings a node checks before it allocates an image (ComputeContext::check_image_size): pixels
// per image (EvalOptions::max_image_pixels, graphrun --max-pixels) and the in-memory cache budget
// (CacheOptions::memory_budget_bytes). The error names the node, the param and the size asked for.
#include <gtest/gtest.h>

#include "test_support.h"
#include "texgraph/export.h"
#include "texgraph/json.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// reliability.ask_image: asks for a width x height x channels float image, then allocates it.
NodeSpec ask_spec() {
  return {
      .type = "reliability.ask_image",
      .doc = "Test node: checks an image size with the context, then allocates it.",
      .outputs = {{.name = "image", .type = "image", .doc = "the image"}},
      .params = {{.name = "width", .type = ParamType::Int, .default_value = 8, .doc = "pixels across"},
                 {.name = "height", .type = ParamType::Int, .default_value = 8, .doc = "pixels down"},
                 {.name = "channels", .type = ParamType::Int, .default_value = 1, .doc = "channels"}},
      .cache = CachePolicy::None,
  };
}
void ask_compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  int64_t w = p.get_int("width"), h = p.get_int("height"), c = p.get_int("channels");
  ctx.check_image_size("width", w, h, c);
  ctx.set_output("image", std::make_shared<Image>(ImageBuffer(int(w), int(h), int(c)), ImageRole::Data));
}
TEXGRAPH_REGISTER_NODE(ask_spec(), ask_compute);

// The ComputeError message of asking for this size, or "" if the evaluation succeeded.
std::string ask(int64_t w, int64_t h, int64_t c, int64_t max_pixels, uint64_t memory_budget) {
  reltest::TempDir dir;
  json doc = {
      {"texgraph", 1},
      {"nodes",
       {{"ask",
         {{"type", "reliability.ask_image"}, {"params", {{"width", w}, {"height", h}, {"channels", c}}}}}}}};
  auto g = reltest::load(doc, dir.path()).resolve(dir / "out");
  CacheOptions cache;
  cache.use_disk = false;
  cache.memory_budget_bytes = memory_budget;
  Evaluator evaluator(cache);
  EvalOptions opt;
  opt.max_image_pixels = max_pixels;
  try {
    evaluator.evaluate(g, opt);
    return "";
  } catch (const ComputeError& e) {
    EXPECT_EQ(e.node(), "ask");
    EXPECT_EQ(e.param(), "width");
    return e.what();
  }
}

TEST(Limits, PixelCeilingIsCheckedBeforeAllocation) {
  // 65536 x 65536 x 4 floats = 64 GiB: allocating it first would fail on any test machine.
  std::string m = ask(65536, 65536, 4, int64_t(1) << 28, 1ull << 30);
  EXPECT_NE(m.find("node 'ask' param 'width'"), std::string::npos) << m;
  EXPECT_NE(m.find("65536x65536 = 4294967296 pixels exceeds the limit of 268435456 pixels"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("64.0 GiB"), std::string::npos) << m;
}

TEST(Limits, SizesWhoseProductOverflowsAreRefusedNotWrapped) {
  // 2^40 x 2^40 pixels: the product does not fit in 64 bits; it must be refused, not wrap to a small number.
  int64_t huge = int64_t(1) << 40;
  std::string m = ask(huge, huge, 4, int64_t(1) << 28, 1ull << 30);
  EXPECT_NE(m.find("1099511627776x1099511627776 = 1208925819614629174706176 pixels exceeds the limit"),
            std::string::npos)
      << m;
  EXPECT_NE(ask(int64_t(1) << 62, 4, 1, int64_t(1) << 28, 1ull << 30).find("exceeds the limit"),
            std::string::npos);
}

TEST(Limits, MaxPixelsIsInclusive) {
  EXPECT_EQ(ask(100, 10, 1, 1000, 1ull << 30), "");
  EXPECT_NE(ask(101, 10, 1, 1000, 1ull << 30).find("101x10 = 1010 pixels exceeds the limit of 1000"),
            std::string::npos);
}

TEST(Limits, ImageLargerThanTheMemoryBudgetIsRefused) {
  // 1024 x 1024 x 2 floats = 8 MiB against a 4 MiB budget; 512 x 512 x 2 = 2 MiB fits.
  std::string m = ask(1024, 1024, 2, int64_t(1) << 28, 4ull << 20);
  EXPECT_NE(
      m.find(
          "1024x1024x2 float image needs 8.0 MiB, more than the memory budget for cached values (4.0 MiB)"),
      std::string::npos)
      << m;
  EXPECT_EQ(ask(512, 512, 2, int64_t(1) << 28, 4ull << 20), "");
}

TEST(Limits, ZeroAndNegativeSizesAreRefused) {
  EXPECT_NE(ask(0, 10, 1, 1000, 1ull << 30).find("image size 0x10 must be positive"), std::string::npos);
  EXPECT_NE(ask(10, -3, 1, 1000, 1ull << 30).find("image size 10x-3 must be positive"), std::string::npos);
}

}  // namespace
TEXGRAPH_END_NAMESPACE  // namespace texgraph
