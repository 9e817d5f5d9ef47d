#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/png_writer.h"
#include "image/srgb.h"
#include "test_util.h"

using namespace texgraph;
using namespace texgraph::imaging;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "texgraph_png_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST(PngWriter, DecodesExactlyForEveryLayoutDepthFilterAndStrategy) {
  // 600 rows span three 256-row deflate bands; libpng (through OIIO) must decode every sample as
  // round(levels * v) (data) or the sRGB quantizer's value (colour channels, alpha linear).
  TempDir d;
  for (int c = 1; c <= 4; ++c) {
    const ImageBuffer img = texgraph::testing::random_image(37, 600, c, uint32_t(40 + c));
    for (int bits : {8, 16})
      for (PngFilter f : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Paeth})
        for (bool srgb : {false, true})
          for (PngStrategy s : {PngStrategy::Default, PngStrategy::Rle, PngStrategy::Huffman}) {
            const fs::path p = d.path / "t.png";
            PngEncodeOptions o;
            o.bits = bits;
            o.filter = f;
            o.srgb = srgb;
            o.level = bits == 8 ? 1 : 6;
            o.strategy = s;
            write_png(img, p.string(), o, 2);
            OIIO::ImageSpec config;
            config.attribute("oiio:UnassociatedAlpha", 1);  // do not premultiply on read
            auto in = OIIO::ImageInput::open(p.string(), &config);
            ASSERT_TRUE(in) << OIIO::geterror();
            ASSERT_EQ(in->spec().nchannels, c);
            ASSERT_EQ(in->spec().format.size(), size_t(bits / 8));
            if (srgb) {
              EXPECT_EQ(in->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
            }
            std::vector<uint16_t> px(img.pixels.size());
            ASSERT_TRUE(in->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT16, px.data()));
            const int alpha = (c == 2 || c == 4) ? c - 1 : -1;
            for (size_t i = 0; i < px.size(); ++i) {
              const float v = img.pixels[i];
              const bool colour = srgb && int(i % size_t(c)) != alpha;
              // OIIO widens 8-bit to 16 bits as q * 257.
              const uint16_t want = bits == 8 ? uint16_t((colour ? linear_to_srgb8(v) : quantize8(v)) * 257)
                                              : (colour ? linear_to_srgb16(v) : quantize16(v));
              ASSERT_EQ(px[i], want) << c << " " << bits << " " << int(f) << " " << srgb << " " << int(s)
                                     << " at " << i;
            }
          }
  }
}

TEST(PngWriter, SameBytesForAnyThreadCount) {
  TempDir d;
  const ImageBuffer img = texgraph::testing::random_image(300, 700, 3, 2);
  PngEncodeOptions o;
  o.srgb = true;
  write_png(img, (d.path / "a.png").string(), o, 1);
  write_png(img, (d.path / "b.png").string(), o, 2);
  write_png(img, (d.path / "c.png").string(), o, 3);
  const std::string a = bytes_of(d.path / "a.png");
  EXPECT_EQ(a, bytes_of(d.path / "b.png"));
  EXPECT_EQ(a, bytes_of(d.path / "c.png"));
  EXPECT_THROW(write_png(ImageBuffer(2, 2, 5), (d.path / "x.png").string(), o), std::invalid_argument);
  o.bits = 12;
  EXPECT_THROW(write_png(img, (d.path / "x.png").string(), o), std::invalid_argument);
}
