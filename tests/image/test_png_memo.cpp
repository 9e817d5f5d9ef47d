// The store of encoded PNGs (image/png_memo.h): a hit gives exactly encode_png's bytes, a change of
// one sample or of an option is a miss, and callers racing for one image encode it once.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "image/png_memo.h"
#include "test_util.h"

using namespace texgraph;
using namespace texgraph::imaging;

TEST(PngMemo, HitsGiveTheEncodersBytes) {
  const ImageBuffer img = texgraph::testing::random_image(64, 300, 3, 71);
  PngEncodeOptions o;
  o.srgb = true;
  const PngMemoStats s0 = png_memo_stats();
  const PngBytes a = encode_png_shared(img, o, 2);
  const PngBytes b = encode_png_shared(img, o, 1);
  const PngMemoStats s1 = png_memo_stats();
  EXPECT_TRUE(*a == encode_png(img, o, 1));
  EXPECT_EQ(a, b);  // the same stored bytes, not a second encoding
  EXPECT_EQ(s1.misses - s0.misses, 1u);
  EXPECT_EQ(s1.hits - s0.hits, 1u);
}

TEST(PngMemo, OneSampleOrOneOptionIsAnotherEntry) {
  ImageBuffer img = texgraph::testing::random_image(50, 40, 4, 72);
  PngEncodeOptions o;
  const PngBytes a = encode_png_shared(img, o);
  o.srgb = true;
  const PngBytes b = encode_png_shared(img, o);
  EXPECT_TRUE(*a != *b);
  EXPECT_TRUE(*b == encode_png(img, o, 1));
  float& v = img.pixels[img.pixels.size() / 2];
  v = v > 0.5f ? 0.1f : 0.9f;
  const PngBytes c = encode_png_shared(img, o);
  EXPECT_TRUE(*b != *c);
  EXPECT_TRUE(*c == encode_png(img, o, 1));
  // Same samples, other shape: another file.
  ImageBuffer wide = img;
  wide.width = img.height, wide.height = img.width;
  EXPECT_TRUE(*encode_png_shared(wide, o) == encode_png(wide, o, 1));
}

TEST(PngMemo, RacingCallersEncodeOnce) {
  const ImageBuffer img = texgraph::testing::random_image(128, 1100, 3, 73);  // five bands
  PngEncodeOptions o;
  const std::string want = encode_png(img, o, 1);
  const PngMemoStats s0 = png_memo_stats();
  std::atomic<int> wrong{0};
  tbb::parallel_for(0, 16, [&](int) {
    if (*encode_png_shared(img, o) != want) ++wrong;
  });
  const PngMemoStats s1 = png_memo_stats();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(s1.misses - s0.misses, 1u);
  EXPECT_EQ(s1.hits - s0.hits, 15u);
}

TEST(PngMemo, BadImagesThrowAndLeaveNoEntry) {
  const PngMemoStats s0 = png_memo_stats();
  EXPECT_THROW(encode_png_shared(ImageBuffer(2, 2, 5), PngEncodeOptions{}), std::invalid_argument);
  EXPECT_THROW(encode_png_shared(ImageBuffer(2, 2, 5), PngEncodeOptions{}), std::invalid_argument);
  EXPECT_EQ(png_memo_stats().entries, s0.entries);
}
