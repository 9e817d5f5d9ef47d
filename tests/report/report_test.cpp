// The report's image statistics and previews against values worked out by hand, and what it writes.
#include "report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "texgraph/json.h"
#include "thumbnail.h"

namespace {

using texgraph::Image;
using texgraph::ImageBuffer;
using texgraph::ImageRole;

TEST(Downsample, AveragesWholeBlocks) {
  ImageBuffer b(4, 2, 1);
  const float v[] = {1, 2, 3, 4, 5, 6, 7, 8};  // rows: 1 2 3 4 / 5 6 7 8
  for (int i = 0; i < 8; ++i) b.pixels[size_t(i)] = v[i];
  auto d = graphrun::downsample(b, 2, 1);
  ASSERT_EQ(d.width, 2);
  EXPECT_FLOAT_EQ(d.at(0, 0), (1 + 2 + 5 + 6) / 4.f);
  EXPECT_FLOAT_EQ(d.at(1, 0), (3 + 4 + 7 + 8) / 4.f);
}

TEST(Downsample, WeighsPartlyCoveredTexelsByOverlap) {
  ImageBuffer b(3, 1, 1);
  b.pixels[0] = 3, b.pixels[1] = 6, b.pixels[2] = 9;
  auto d = graphrun::downsample(b, 2, 1);  // each output texel covers 1.5 source texels
  EXPECT_FLOAT_EQ(d.at(0, 0), (3 * 1.0f + 6 * 0.5f) / 1.5f);
  EXPECT_FLOAT_EQ(d.at(1, 0), (6 * 0.5f + 9 * 1.0f) / 1.5f);
}

TEST(ImageStats, CountsNonFiniteValuesAndLeavesThemOutOfTheRange) {
  ImageBuffer b(2, 2, 2);  // channel 0: 0, 4, NaN, -2; channel 1: 1 everywhere
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float v[] = {0, 1, 4, 1, nan, 1, -2, 1};
  for (int i = 0; i < 8; ++i) b.pixels[size_t(i)] = v[i];
  Image im(std::move(b), ImageRole::Data);
  auto s = graphrun::image_stats(im);
  ASSERT_EQ(s.channel.size(), 2u);
  EXPECT_EQ(s.channel[0].non_finite, 1u);
  EXPECT_DOUBLE_EQ(s.channel[0].min, -2);
  EXPECT_DOUBLE_EQ(s.channel[0].max, 4);
  EXPECT_DOUBLE_EQ(s.channel[0].mean, 2.0 / 3.0);
  EXPECT_EQ(s.channel[0].nonzero, 2u);
  EXPECT_DOUBLE_EQ(s.channel[1].mean, 1);
  EXPECT_FALSE(s.color);
}

TEST(Thumbnail, StretchesADataImageFromZeroToItsMaximum) {
  ImageBuffer b(2, 1, 1);
  b.pixels[0] = 5, b.pixels[1] = 10;  // contacts per texel
  Image im(std::move(b), ImageRole::Data);
  auto t = graphrun::make_thumbnail(im, graphrun::image_stats(im), 256);
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_DOUBLE_EQ(t.hi, 10);
  EXPECT_FLOAT_EQ(t.pixels.at(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(t.pixels.at(1, 0), 1.0f);
  EXPECT_FALSE(t.srgb);
}

TEST(Thumbnail, ShowsAUnitRangeDataImageUnstretchedAndColourAsItIs) {
  ImageBuffer h(1, 1, 1);
  h.pixels[0] = 0.25f;  // a height map whose values span only [0.25, 0.25]
  Image height(std::move(h), ImageRole::Data);
  auto t = graphrun::make_thumbnail(height, graphrun::image_stats(height), 256);
  EXPECT_FLOAT_EQ(t.pixels.at(0, 0), 0.25f);

  ImageBuffer c(1, 1, 4);
  c.pixels = {0.5f, 2.0f, -1.0f, 0.75f};
  Image colour(std::move(c), ImageRole::Color);
  auto tc = graphrun::make_thumbnail(colour, graphrun::image_stats(colour), 256);
  EXPECT_TRUE(tc.srgb);
  ASSERT_EQ(tc.pixels.channels, 4);  // alpha kept
  EXPECT_FLOAT_EQ(tc.pixels.at(0, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(tc.pixels.at(0, 0, 1), 1.0f);
  EXPECT_FLOAT_EQ(tc.pixels.at(0, 0, 2), 0.0f);
  EXPECT_FLOAT_EQ(tc.pixels.at(0, 0, 3), 0.75f);
}

TEST(Thumbnail, FitsTheLongerSide) {
  Image im(ImageBuffer(1000, 250, 1, 0.5f), ImageRole::Data);
  auto t = graphrun::make_thumbnail(im, graphrun::image_stats(im), 256);
  EXPECT_EQ(t.pixels.width, 256);
  EXPECT_EQ(t.pixels.height, 64);
}

TEST(NodesNeededByOutputs, FollowsInputsAndLeavesOutUnusedNodes) {
  auto g = texgraph::Graph::load_string(R"({"texgraph": 1, "nodes": {
      "a": {"type": "const.number", "params": {"value": 1}},
      "b": {"type": "const.number", "params": {"value": 2}},
      "unused": {"type": "const.number", "params": {"value": 3}},
      "sum": {"type": "math.add", "inputs": {"values": ["a", "b"]}}},
      "outputs": ["sum"]})",
                                        ".");
  auto r = g.resolve(std::filesystem::temp_directory_path());
  auto needed = graphrun::nodes_needed_by_outputs(r);
  std::sort(needed.begin(), needed.end());
  EXPECT_EQ(needed, (std::vector<std::string>{"a", "b", "sum"}));
}

}  // namespace

namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// data.js is "window.TEXGRAPH_REPORT = {...};"
texgraph::json report_data(const std::filesystem::path& dir) {
  auto text = read_text(dir / "report" / "data.js");
  auto begin = text.find('='), end = text.rfind(';');
  return texgraph::json::parse(text.substr(begin + 1, end - begin - 1));
}

TEST(ReportWriter, WritesTheRunsNodesImagesAndWarnings) {
  auto dir = std::filesystem::temp_directory_path() / ("texgraph-report-test-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  auto g = texgraph::Graph::load_string(R"({"texgraph": 1, "nodes": {
      "img": {"type": "util.image", "params": {"width": 8, "height": 4, "channels": 1, "value": 3}}},
      "outputs": ["img"]})",
                                        ".");
  auto r = g.resolve(dir);
  texgraph::Evaluator ev(texgraph::CacheOptions{false});
  auto result = ev.evaluate(r);
  result.warnings.push_back({"img", "util.image", "a warning the report must list"});
  graphrun::ReportWriter writer(dir);
  auto page = writer.write(g, r, result, {"g.json", {}, 1, false});
  EXPECT_TRUE(std::filesystem::exists(page));
  auto data = report_data(dir);
  ASSERT_EQ(data["nodes"].size(), 1u);
  auto& image = data["nodes"][0]["outputs"][0]["image"];
  EXPECT_EQ(image["width"], 8);
  EXPECT_EQ(image["height"], 4);
  EXPECT_DOUBLE_EQ(image["channel_stats"][0]["min"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(image["channel_stats"][0]["max"].get<double>(), 3.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / image["thumbnail"].get<std::string>()));
  ASSERT_EQ(data["warnings"].size(), 1u);
  EXPECT_EQ(data["warnings"][0]["message"], "a warning the report must list");
  EXPECT_EQ(data["nodes"][0]["cache"], "computed");
  std::filesystem::remove_all(dir);
}

}  // namespace
