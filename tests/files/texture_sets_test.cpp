// Several scratchees in one run, each with its own texture set: a run of the default graph naming
// several scratchees (or pairs mixing scratchers and scratchees) writes each scratchee's maps into a
// folder of its own, byte for byte what a run naming only that scratchee writes. The reference is
// those separate runs of the same binary: the claim is exactly that they agree.
//
// The bench, one skinned mesh "body" with a material per part, keyed at 30 fps for 2 s:
//   primitive 0, material "left_mat":  a 2 m x 1 m plate in y = 0, z in [-1, 0], bound to "base";
//   primitive 1, material "right_mat": the same for z in [0, 1], bound to "base";
//   primitive 2, material "tip_mat":   a 10 cm triangle straddling z = 0 (over both plates), bound to
//                                      "arm", which comes down at 1 m/s and slides along +x at 0.4 m/s;
//   primitive 3, material "pad_mat":   a 10 cm triangle over the right plate only, 2 cm lower, on "arm".
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "graphrun_support.h"
#include "texgraph/json.h"
#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

std::string bench_gltf() {
  GltfBuilder b;
  b.doc["materials"] = json::array();
  for (const char* m : {"left_mat", "right_mat", "tip_mat", "pad_mat"})
    b.doc["materials"].push_back({{"name", m}});
  using Part = GltfBuilder::SkinnedPrimitive;
  const std::vector<Vec2> quad_uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  const std::vector<Part> parts = {
      {{{-1, 0, -1}, {1, 0, -1}, {1, 0, 0}, {-1, 0, 0}}, quad_uv, {0, 2, 1, 0, 3, 2}, {0}},
      {{{-1, 0, 0}, {1, 0, 0}, {1, 0, 1}, {-1, 0, 1}}, quad_uv, {0, 2, 1, 0, 3, 2}, {0}},
      {{{-0.05f, 1, -0.05f}, {0.05f, 1, -0.05f}, {0, 1, 0.05f}}, {{0, 0}, {1, 0}, {0.5f, 1}}, {0, 1, 2}, {1}},
      {{{-0.05f, 0.98f, 0.45f}, {0.05f, 0.98f, 0.45f}, {0, 0.98f, 0.55f}},
       {{0, 0}, {1, 0}, {0.5f, 1}},
       {0, 1, 2},
       {1}}};
  b.add_skinned_mesh("body", parts);
  std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int ibm_acc = b.add_floats(ibm, 16);
  b.add_node({{"mesh", 0}, {"skin", 0}}, true);
  const int base = b.add_node({{"name", "base"}}, true);
  const int arm = b.add_node({{"name", "arm"}}, true);
  b.doc["skins"] = json::array({{{"joints", {base, arm}}, {"inverseBindMatrices", ibm_acc}}});
  std::vector<float> times;
  std::vector<Vec3> arm_at;
  for (int k = 0; k <= 60; ++k) {
    const float t = float(k) / 30.f;
    times.push_back(t);
    arm_at.push_back({0.4f * t - 0.4f, -t, 0});
  }
  b.animate_translation(arm, times, arm_at);
  return b.gltf_text();
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Bench {
  TempDir dir{"texture_sets"};
  Bench() { write_file(dir / "bench.gltf", bench_gltf()); }
  // The whole default graph, model.glb and uv_layout.glb included.
  CommandResult run(const std::string& out, const std::string& args) const {
    return run_graphrun(dir.path(), "scratch_default.json --no-cache --out " + out +
                                        " --set scene=bench.gltf --set threshold=5cm "
                                        "--set resolution=[64,64] " +
                                        args);
  }
};

// Every file of the part's folder in `multi` equals the same file of the single run, and the map
// is not blank (a blank pair would agree trivially).
void expect_same_maps(const fs::path& multi, const fs::path& single,
                      const std::vector<std::string>& files = default_graph_outputs()) {
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(single / f)) << single / f;
    ASSERT_TRUE(fs::exists(multi / f)) << multi / f;
    EXPECT_TRUE(bytes_of(multi / f) == bytes_of(single / f)) << multi / f << " differs from " << single / f;
  }
  EXPECT_GT(lit_box(read_picture(single / "counts.exr")).count, 0u) << single;
}

TEST(TextureSets, SeveralScratcheesGiveTheMapsOfSeparateRuns) {
  Bench b;
  const auto multi = b.run("multi",
                           "--set scratcher=material:tip_mat "
                           "--set 'scratchee=[\"material:left_mat\",\"material:right_mat\"]'");
  ASSERT_EQ(multi.exit_code, 0) << multi.output;
  for (const char* part : {"left_mat", "right_mat"}) {
    const auto single =
        b.run(std::string("single_") + part,
              std::string("--set scratcher=material:tip_mat --set scratchee=material:") + part);
    ASSERT_EQ(single.exit_code, 0) << single.output;
    // One scratchee: the files stay where they always were, no folder.
    EXPECT_FALSE(fs::exists(b.dir / ("single_" + std::string(part)) / part));
    expect_same_maps(b.dir / "multi" / part, b.dir / ("single_" + std::string(part)));
  }
  // Nothing of a single-scratchee layout at the top of a several-scratchee run.
  EXPECT_FALSE(fs::exists(b.dir / "multi" / "counts.exr"));
}

TEST(TextureSets, PairsMixingScratchersAndScratchees) {
  Bench b;
  const std::string tip_left = "material:tip_mat>material:left_mat",
                    pad_right = "material:pad_mat>material:right_mat",
                    tip_right = "material:tip_mat>material:right_mat";
  const auto multi = b.run(
      "multi", "--set 'sample.pairs=[\"" + tip_left + "\",\"" + pad_right + "\",\"" + tip_right + "\"]'");
  ASSERT_EQ(multi.exit_code, 0) << multi.output;
  const auto left = b.run("left", "--set 'sample.pairs=[\"" + tip_left + "\"]'");
  const auto right = b.run("right", "--set 'sample.pairs=[\"" + pad_right + "\",\"" + tip_right + "\"]'");
  ASSERT_EQ(left.exit_code, 0) << left.output;
  ASSERT_EQ(right.exit_code, 0) << right.output;
  expect_same_maps(b.dir / "multi" / "left_mat", b.dir / "left");
  expect_same_maps(b.dir / "multi" / "right_mat", b.dir / "right");
  // The right plate has two scratchers: more contacts than the tip alone gives it.
  const auto tip_only = b.run("tip_only", "--set 'sample.pairs=[\"" + tip_right + "\"]'");
  ASSERT_EQ(tip_only.exit_code, 0) << tip_only.output;
  EXPECT_GT(lit_box(read_picture(b.dir / "right" / "counts.exr")).total,
            lit_box(read_picture(b.dir / "tip_only" / "counts.exr")).total);
}

TEST(TextureSets, AWarningNamesItsPart) {
  Bench b;
  // The pad never reaches the left plate's threshold: zero contacts there, and only there.
  const auto run = b.run("multi",
                         "--set 'sample.pairs=[\"material:pad_mat>material:left_mat\","
                         "\"material:tip_mat>material:right_mat\"]'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("part 'material:left_mat': no contacts"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("part 'material:right_mat': no contacts"), std::string::npos) << run.output;
}

TEST(TextureSets, EveryOutputOfTheDefaultGraphOnNamedParts) {
  // builtin:robot's arm sweeps its body and its upper arm: two scratchees named by node, the whole
  // default graph, model.glb included.
  TempDir dir("texture_sets_robot");
  auto run = [&](const std::string& out, const std::string& scratchee) {
    return run_graphrun(dir.path(),
                        "scratch_default.json --no-cache --out " + out +
                            " --set scene=builtin:robot --set scratcher=arm --set resolution=[64,64] "
                            "--set 'scratchee=" +
                            scratchee + "'");
  };
  const auto multi = run("multi", "[\"body\",\"upper_arm\"]");
  ASSERT_EQ(multi.exit_code, 0) << multi.output;
  auto files = default_graph_outputs();
  files.push_back("model.glb");
  for (const char* part : {"body", "upper_arm"}) {
    const auto single = run(part, part);
    ASSERT_EQ(single.exit_code, 0) << single.output;
    expect_same_maps(dir / "multi" / part, dir / part, files);
  }
}

TEST(TextureSets, FolderNamesAreOnePathComponentEach) {
  EXPECT_EQ(part_folders({"knee", "body/3", "a b", "knee", ".."}),
            (std::vector<std::string>{"knee", "body_3", "a_b", "knee_2", "part.."}));
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
