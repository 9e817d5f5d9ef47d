#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>

#include "image/colormap.h"
#include "image/image_io.h"
#include "image/srgb.h"
#include "texgraph/node.h"

using namespace texgraph;
using namespace texgraph::imaging;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "texgraph_image_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& n) const { return (path / n).string(); }
};

double dec(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }

// The file's samples as stored, read with OpenImageIO directly (not through texgraph's reader).
template <class T>
std::vector<T> raw(const std::string& path, OIIO::TypeDesc t, int* channels = nullptr) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path;
  const auto& s = in->spec();
  std::vector<T> v(size_t(s.width) * size_t(s.height) * size_t(s.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, t, v.data()));
  if (channels) *channels = s.nchannels;
  return v;
}

}  // namespace

TEST(ImageIo, HeatMapPngShowsExactlyValueOverMax) {
  // The thesis ramp through colormap and an 8-bit PNG: red = round(255 v / max), green = 255 - red, blue 0,
  // alpha 255, and (0,0,0,0) where the bin is empty.
  TempDir d;
  ImageBuffer counts(256, 1, 1);
  for (int k = 0; k < 256; ++k) counts.at(k, 0) = float(k) * 3.f;
  const ImageBuffer heat = colormap(counts, ColormapName::Thesis, 255.0 * 3.0);
  write_buffer(heat, ImageRole::Color, d / "heat.png");
  int nc = 0;
  const auto px = raw<uint8_t>(d / "heat.png", OIIO::TypeDesc::UINT8, &nc);
  ASSERT_EQ(nc, 4);
  for (int k = 0; k < 256; ++k) {
    const uint8_t* p = &px[size_t(k) * 4];
    if (k == 0) {
      EXPECT_EQ(p[0] + p[1] + p[2] + p[3], 0);
      continue;
    }
    EXPECT_EQ(p[0], k);
    EXPECT_EQ(p[1], 255 - k);
    EXPECT_EQ(p[2], 0);
    EXPECT_EQ(p[3], 255);
  }
}

TEST(ImageIo, ColourPngRoundTripsThroughSrgb) {
  TempDir d;
  ImageBuffer b(16, 16, 3);
  for (size_t i = 0; i < b.pixels.size(); ++i) b.pixels[i] = float(dec(double(i % 256) / 255.0));
  write_buffer(b, ImageRole::Color, d / "c.png");
  const auto px = raw<uint8_t>(d / "c.png", OIIO::TypeDesc::UINT8);
  for (size_t i = 0; i < px.size(); ++i) ASSERT_EQ(px[i], i % 256);
  const Image back = read_image_file(d / "c.png");
  EXPECT_EQ(back.role, ImageRole::Color);
  for (size_t i = 0; i < b.pixels.size(); ++i) ASSERT_FLOAT_EQ(back.first().pixels[i], b.pixels[i]);
  // Forced data: the stored numbers / 255.
  ReadOptions o;
  o.role = RoleChoice::Data;
  const Image asdata = read_image_file(d / "c.png", o);
  EXPECT_FLOAT_EQ(asdata.first().pixels[200], 200.f / 255.f);
}

TEST(ImageIo, DataHeightIs16BitPngAsIs) {
  TempDir d;
  ImageBuffer h(5, 3, 1);
  for (size_t i = 0; i < h.pixels.size(); ++i) h.pixels[i] = float(i) / 14.f;
  EXPECT_EQ(auto_bits(d / "h.png", ImageRole::Data, 1), Bits::U16);
  write_buffer(h, ImageRole::Data, d / "h.png");
  const auto px = raw<uint16_t>(d / "h.png", OIIO::TypeDesc::UINT16);
  for (size_t i = 0; i < px.size(); ++i) EXPECT_EQ(px[i], uint16_t(std::lround(65535.0 * float(i) / 14.f)));
  const Image back = read_image_file(d / "h.png");
  EXPECT_EQ(back.role, ImageRole::Data);
  EXPECT_NEAR(back.first().pixels[7], 0.5f, 1e-5);
}

TEST(ImageIo, ExrFloatExactAndColourAlphaPremultipliedOnDisk) {
  TempDir d;
  ImageBuffer f(7, 5, 1);
  for (size_t i = 0; i < f.pixels.size(); ++i) f.pixels[i] = float(i) * 1234.5678f;
  write_buffer(f, ImageRole::Data, d / "counts.exr");
  EXPECT_EQ(read_image_file(d / "counts.exr").first().pixels, f.pixels);
  ImageBuffer c(2, 1, 4);
  c.pixels = {0.5f, 0.25f, 1.f, 0.5f, 0.75f, 0.75f, 0.75f, 1.f};
  write_buffer(c, ImageRole::Color, d / "rgba.exr");
  const auto px = raw<float>(d / "rgba.exr", OIIO::TypeDesc::FLOAT);
  EXPECT_FLOAT_EQ(px[0], 0.25f);  // 0.5 * alpha 0.5
  EXPECT_FLOAT_EQ(px[2], 0.5f);
  EXPECT_FLOAT_EQ(px[4], 0.75f);
  const Image back = read_image_file(d / "rgba.exr");
  EXPECT_EQ(back.role, ImageRole::Color);
  for (size_t i = 0; i < c.pixels.size(); ++i) EXPECT_NEAR(back.first().pixels[i], c.pixels[i], 1e-3);
}

TEST(ImageIo, UdimTilesWriteAndReadBack) {
  TempDir d;
  Image img;
  img.role = ImageRole::Data;
  img.tiles.push_back({1001, ImageBuffer(4, 4, 1, 0.25f)});
  img.tiles.push_back({1012, ImageBuffer(4, 4, 1, 0.75f)});
  const auto files = write_image_file(img, d / "counts.<UDIM>.exr");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_TRUE(fs::exists(d / "counts.1001.exr"));
  EXPECT_TRUE(fs::exists(d / "counts.1012.exr"));
  const Image back = read_image_file(d / "counts.<UDIM>.exr");
  ASSERT_EQ(back.tiles.size(), 2u);
  EXPECT_EQ(back.tiles[1].udim, 1012);
  EXPECT_EQ(back.tiles[1].buffer.at(2, 2), 0.75f);
  // Without <UDIM>: the first tile only.
  EXPECT_EQ(write_image_file(img, d / "one.exr").size(), 1u);
  EXPECT_EQ(read_image_file(d / "one.exr").first().at(0, 0), 0.25f);
}

TEST(ImageIo, AtomicAndFingerprinted) {
  TempDir d;
  const WrittenFile f = write_buffer(ImageBuffer(8, 8, 3, 0.5f), ImageRole::Color, d / "sub/a.png");
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(fs::path(d / "sub"))) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary file left behind
  const WrittenFiles::File fp = fingerprint_file(f.path);
  EXPECT_EQ(f.size, fp.size);
  EXPECT_EQ(f.mtime_ns, fp.mtime_ns);
  WrittenFiles w;
  w.files.push_back({f.path, f.size, f.mtime_ns});
  EXPECT_TRUE(w.still_on_disk());
}

TEST(ImageIo, RefusesImpossibleFormatsAndSelectsChannels) {
  TempDir d;
  const ImageBuffer b(4, 4, 4, 0.5f);
  WriteOptions o;
  o.bits = Bits::U16;
  EXPECT_THROW(write_buffer(b, ImageRole::Color, d / "x.jpg", o), std::invalid_argument);
  o.bits = Bits::Half;
  EXPECT_THROW(write_buffer(b, ImageRole::Color, d / "x.png", o), std::invalid_argument);
  o.bits = Bits::U8;
  EXPECT_THROW(write_buffer(b, ImageRole::Color, d / "x.exr", o), std::invalid_argument);
  EXPECT_THROW(write_buffer(b, ImageRole::Color, d / "x.nosuchformat"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(d / "x.png"));
  // JPEG drops alpha.
  write_buffer(b, ImageRole::Color, d / "x.jpg");
  int nc = 0;
  raw<uint8_t>(d / "x.jpg", OIIO::TypeDesc::UINT8, &nc);
  EXPECT_EQ(nc, 3);
  ImageBuffer rgba(2, 2, 4, 1.f);
  rgba.at(1, 1, 3) = 0.2f;
  write_buffer(rgba, ImageRole::Color, d / "rgba.png");
  ReadOptions ro;
  ro.channels = {"A"};
  const Image a = read_image_file(d / "rgba.png", ro);
  EXPECT_EQ(a.first().channels, 1);
  EXPECT_EQ(a.role, ImageRole::Data);
  EXPECT_NEAR(a.first().at(1, 1), 0.2f, 0.5f / 255.f);
  ro.channels = {"Q"};
  EXPECT_THROW(read_image_file(d / "rgba.png", ro), std::invalid_argument);
  EXPECT_THROW(read_image_file(d / "missing.png"), std::runtime_error);
}

TEST(ImageIo, StraightAlphaSurvivesPngRoundTrip) {
  // Half-transparent mid grey: stored straight in the PNG (colour not multiplied by alpha) and read back
  // straight.
  TempDir d;
  ImageBuffer b(3, 1, 4);
  b.pixels = {0.5f, 0.5f, 0.5f, 0.25f, 1.f, 0.f, 0.f, 0.5f, 0.2f, 0.4f, 0.6f, 1.f};
  write_buffer(b, ImageRole::Color, d / "a.png");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(d / "a.png", &config);
  ASSERT_TRUE(in);
  std::vector<uint8_t> px(12);
  in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data());
  EXPECT_EQ(px[0], linear_to_srgb8(0.5f));
  EXPECT_EQ(px[3], 64);  // 0.25 * 255 = 63.75
  const Image back = read_image_file(d / "a.png");
  for (size_t i = 0; i < b.pixels.size(); ++i) EXPECT_NEAR(back.first().pixels[i], b.pixels[i], 0.004f) << i;
}

TEST(ImageIo, TiffSixteenBitColourAndFloatDataJpegRead) {
  TempDir d;
  ImageBuffer c(6, 4, 3);
  for (size_t i = 0; i < c.pixels.size(); ++i) c.pixels[i] = float(i) / float(c.pixels.size());
  WriteOptions o;
  o.bits = Bits::U16;
  write_buffer(c, ImageRole::Color, d / "c16.tif", o);
  const auto px = raw<uint16_t>(d / "c16.tif", OIIO::TypeDesc::UINT16);
  for (size_t i = 0; i < px.size(); ++i) ASSERT_EQ(px[i], linear_to_srgb16(c.pixels[i])) << i;
  const Image back = read_image_file(d / "c16.tif");
  EXPECT_EQ(back.role, ImageRole::Color);
  for (size_t i = 0; i < c.pixels.size(); ++i) EXPECT_NEAR(back.first().pixels[i], c.pixels[i], 2e-5f) << i;
  ImageBuffer h(5, 5, 1);
  for (size_t i = 0; i < h.pixels.size(); ++i) h.pixels[i] = -3.5f + float(i);
  o.bits = Bits::Float;
  write_buffer(h, ImageRole::Data, d / "h.tif", o);
  EXPECT_EQ(read_image_file(d / "h.tif").first().pixels, h.pixels);  // data floats as they are, negatives too
  // JPEG: lossy, but a flat colour comes back within a couple of 8-bit levels after decoding.
  write_buffer(ImageBuffer(16, 16, 3, 0.2f), ImageRole::Color, d / "f.jpg");
  const Image j = read_image_file(d / "f.jpg");
  EXPECT_EQ(j.role, ImageRole::Color);
  EXPECT_NEAR(linear_to_srgb8(j.first().at(8, 8, 1)), linear_to_srgb8(0.2f), 2);
}
