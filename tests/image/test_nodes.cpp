// The image node types through the registry: declared interfaces (names the default graph relies on),
// a small chain end to end, and errors naming the right param.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <map>
#include <set>

#include "texgraph/domain/contacts.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/image.h"
#include "texgraph/json.h"
#include "texgraph/registry.h"

using namespace texgraph;
namespace fs = std::filesystem;

namespace {

class FakeContext final : public ComputeContext {
 public:
  FakeContext(const NodeType& type, ParamValue params, std::map<std::string, ValuePtr> in, fs::path out = {})
      : params_json_(std::move(params)), in_(std::move(in)), dir_(std::move(out)) {
    for (const auto& p : type.spec.params)
      if (!params_json_.contains(p.name)) params_json_[p.name] = p.default_value;
    view_ = std::make_unique<ParamView>(params_json_, type.spec, "n");
  }
  const ParamView& params() const override { return *view_; }
  ValuePtr input(const std::string& port) const override {
    auto it = in_.find(port);
    return it == in_.end() ? nullptr : it->second;
  }
  std::vector<ValuePtr> inputs(const std::string& port) const override { return {input(port)}; }
  void set_output(const std::string& port, ValuePtr v) override { outputs[port] = std::move(v); }
  void progress(double) override {}
  void warn(std::string message) override { warnings.push_back(std::move(message)); }
  std::vector<std::string> warnings;
  bool cancelled() const override { return false; }
  void check_image_size(const std::string& param, int64_t w, int64_t h, int64_t) const override {
    if (w * h > (int64_t(1) << 24)) throw NodeError(param, "too big");
  }
  const fs::path& out_dir() const override { return dir_; }
  std::map<std::string, ValuePtr> outputs;

 private:
  ParamValue params_json_;
  std::map<std::string, ValuePtr> in_;
  std::unique_ptr<ParamView> view_;
  fs::path dir_;
};

const NodeType& type(const std::string& name) {
  const NodeType* t = find_node_type(name);
  if (!t) throw std::runtime_error("node type not registered: " + name);
  return *t;
}

std::map<std::string, ValuePtr> run(const std::string& name, json params,
                                    std::map<std::string, ValuePtr> in = {}) {
  FakeContext ctx(type(name), std::move(params), std::move(in));
  type(name).compute(ctx);
  return ctx.outputs;
}

// The param a NodeError names, or "<no error>".
std::string error_param(const std::string& name, json params, std::map<std::string, ValuePtr> in = {}) {
  try {
    run(name, std::move(params), std::move(in));
  } catch (const NodeError& e) {
    return e.param();
  }
  return "<no error>";
}

std::shared_ptr<const Image> img(const ValuePtr& v) { return std::dynamic_pointer_cast<const Image>(v); }

std::set<std::string> names(const std::vector<PortSpec>& ports) {
  std::set<std::string> s;
  for (const auto& p : ports) s.insert(p.name);
  return s;
}
std::set<std::string> names(const std::vector<ParamSpec>& params) {
  std::set<std::string> s;
  for (const auto& p : params) s.insert(p.name);
  return s;
}
bool has_all(const std::set<std::string>& have, std::initializer_list<const char*> want) {
  for (const char* w : want)
    if (!have.count(w)) return false;
  return true;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "texgraph_nodes_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

std::shared_ptr<Contacts> arc_contacts() {
  auto c = std::make_shared<Contacts>();
  c->resize(400);
  for (size_t i = 0; i < 400; ++i) {
    const float a = -1.f + 2.f * float(i) / 400.f;
    c->uv[i] = {0.5f + 0.3f * std::sin(a), 0.8f - 0.3f * std::cos(a)};
    c->direction[i] = {std::cos(a), std::sin(a)};
    c->previous[i] = i ? int32_t(i - 1) : -1;
  }
  c->uv[399] = {1.5f, 0.5f};  // one contact in tile 1002
  return c;
}

}  // namespace

TEST(ImageNodes, InterfacesKeepTheirNames) {
  struct Want {
    const char* type;
    std::initializer_list<const char*> in, out, params;
  };
  const Want wants[] = {
      {"histogram", {"contacts"}, {"image", "direction"}, {"resolution", "weight", "splat"}},
      {"filter.box", {"image", "layout"}, {"image"}, {"radius", "radius_uv", "edge", "island_aware"}},
      {"filter.gaussian", {"image", "layout"}, {"image"}, {"sigma", "edge", "island_aware"}},
      {"colormap", {"image"}, {"image"}, {"map", "normalize", "percentile", "value"}},
      {"composite.over", {"fg", "bg", "mask"}, {"image"}, {"padding", "mode", "resize"}},
      {"bump.desaturate_contrast", {"image"}, {"image"}, {"contrast", "pivot"}},
      {"normal.from_height", {"image"}, {"image"}, {"strength", "reference_width", "method", "convention"}},
      {"dilate", {"image", "layout"}, {"image"}, {"pixels"}},
      {"image.read", {}, {"image"}, {"path", "role", "resolution"}},
      {"image.write", {"image"}, {"files"}, {"path", "bits", "compression"}},
      {"uv.mask", {"layout"}, {"image"}, {"resolution"}},
      {"pattern.scratches",
       {"direction", "mask"},
       {"image", "height"},
       {"source", "resolution", "density", "length", "width", "depth", "max_turn"}},
      {"roughness.from_mask", {"mask"}, {"roughness", "metallic"}, {}},
  };
  for (const Want& w : wants) {
    const NodeSpec& s = type(w.type).spec;
    EXPECT_TRUE(has_all(names(s.inputs), w.in)) << w.type;
    EXPECT_TRUE(has_all(names(s.outputs), w.out)) << w.type;
    EXPECT_TRUE(has_all(names(s.params), w.params)) << w.type;
  }
  EXPECT_EQ(type("histogram").spec.outputs.at(0).name, "image");
  EXPECT_EQ(type("histogram").spec.params.at(0).default_value, ParamValue::array({1024, 1024}));
  EXPECT_TRUE(type("image.write").spec.writes_files);
  EXPECT_EQ(type("image.write").spec.cache, CachePolicy::Disk);
}

TEST(ImageNodes, ThesisChainEndToEnd) {
  TempDir d;
  auto h = run("histogram", {{"resolution", {64, 64}}, {"splat", "segment"}}, {{"contacts", arc_contacts()}});
  const auto counts = img(h["image"]);
  ASSERT_EQ(counts->tiles.size(), 2u);
  EXPECT_EQ(counts->tiles[1].udim, 1002);
  EXPECT_EQ(img(h["direction"])->tiles[0].buffer.channels, 2);
  auto smooth = run("filter.box", {{"radius", 2}}, {{"image", h["image"]}});
  auto heat = run("colormap", {}, {{"image", smooth["image"]}});
  EXPECT_EQ(img(heat["image"])->role, ImageRole::Color);
  EXPECT_EQ(img(heat["image"])->tiles[0].buffer.channels, 4);
  auto base = run("image.read", {{"path", "builtin:blue"}, {"resolution", {32, 32}}});  // resampled heat map
  auto scratches = run("pattern.scratches", {{"resolution", {64, 64}}}, {{"direction", h["direction"]}});
  auto albedo =
      run("composite.over", {}, {{"fg", scratches["image"]}, {"bg", base["image"]}, {"mask", heat["image"]}});
  const auto& a = img(albedo["image"])->tiles[0].buffer;
  EXPECT_EQ(a.width, 32);
  EXPECT_EQ(a.channels, 3);
  EXPECT_EQ(a.at(0, 31, 2), 1.f);  // far from the arc: the plain blue base
  auto height = run("bump.desaturate_contrast", {}, {{"image", albedo["image"]}});
  auto normal = run("normal.from_height", {}, {{"image", height["image"]}});
  EXPECT_EQ(img(normal["image"])->tiles[0].buffer.channels, 3);
  auto rough = run("roughness.from_mask", {}, {{"mask", heat["image"]}, {"scratches", scratches["image"]}});
  EXPECT_EQ(img(rough["roughness"])->tiles.size(), 2u);
  const std::string path = (d.path / "counts.<UDIM>.exr").string();
  auto w = run("image.write", {{"path", path}}, {{"image", h["image"]}});
  auto files = std::dynamic_pointer_cast<const WrittenFiles>(w["files"]);
  ASSERT_EQ(files->files.size(), 2u);
  EXPECT_TRUE(files->still_on_disk());
  EXPECT_TRUE(fs::exists(d.path / "counts.1002.exr"));
  auto back = run("image.read", {{"path", (d.path / "counts.1001.exr").string()}});
  EXPECT_EQ(img(back["image"])->tiles[0].buffer.pixels, counts->tiles[0].buffer.pixels);
}

TEST(ImageNodes, IslandAwareDilateAndMask) {
  auto layout = std::make_shared<UvLayout>();
  layout->uv = {{0.f, 0.f}, {0.5f, 0.f}, {0.5f, 1.f}, {0.f, 1.f}};
  layout->triangles = {{0, 1, 2}, {0, 2, 3}};
  layout->island = {0, 0};
  auto mask = run("uv.mask", {{"resolution", {8, 4}}}, {{"layout", layout}});
  const auto& m = img(mask["image"])->tiles[0].buffer;
  EXPECT_EQ(m.at(3, 0), 1.f);
  EXPECT_EQ(m.at(4, 0), 0.f);
  ImageBuffer b(8, 4, 1, 0.f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) b.at(x, y) = 2.f;
  auto in = std::make_shared<Image>(b, ImageRole::Data);
  auto dil = run("dilate", {{"pixels", 2}}, {{"image", in}, {"layout", layout}});
  const auto& o = img(dil["image"])->tiles[0].buffer;
  EXPECT_EQ(o.at(5, 1), 2.f);
  EXPECT_EQ(o.at(6, 1), 0.f);
  auto box = run("filter.box", {{"radius", 3}, {"island_aware", true}}, {{"image", in}, {"layout", layout}});
  EXPECT_EQ(img(box["image"])->tiles[0].buffer.at(3, 2), 2.f);  // no bleeding of the zeros outside
}

TEST(ImageNodes, ErrorsNameTheParam) {
  auto small = std::make_shared<Image>(ImageBuffer(4, 4, 3, 0.5f), ImageRole::Color);
  auto big = std::make_shared<Image>(ImageBuffer(8, 8, 3, 0.5f), ImageRole::Color);
  EXPECT_EQ(error_param("filter.box", {{"island_aware", true}}, {{"image", small}}), "island_aware");
  EXPECT_EQ(error_param("composite.over", {{"resize", false}}, {{"fg", small}, {"bg", big}}), "resize");
  EXPECT_EQ(error_param("composite.over", {{"mode", "premultiplied"}},
                        {{"fg", small}, {"bg", big}, {"mask", small}}),
            "mode");
  EXPECT_EQ(error_param("composite.over", {}, {{"bg", big}}), "fg");
  EXPECT_EQ(error_param("colormap", {{"normalize", "fixed"}, {"value", 0.0}}, {{"image", small}}), "value");
  EXPECT_EQ(error_param("image.read", {{"path", "builtin:nonesuch"}}), "path");
  EXPECT_EQ(error_param("image.read", {{"path", "/nonexistent/x.png"}}), "path");
  EXPECT_EQ(error_param("image.write", {{"path", "/tmp/texgraph_x.jpg"}, {"bits", "16"}}, {{"image", small}}),
            "bits");
  EXPECT_EQ(error_param("dilate", {}, {{"image", small}}), "layout");
  EXPECT_EQ(error_param("histogram", {{"weight", "depth"}},
                        {{"contacts", std::make_shared<Contacts>(*arc_contacts())}}),
            "<no error>");
  auto no_depth = std::make_shared<Contacts>(*arc_contacts());
  no_depth->depth.clear();
  EXPECT_EQ(error_param("histogram", {{"weight", "depth"}}, {{"contacts", no_depth}}), "weight");
  EXPECT_EQ(error_param("histogram", {{"resolution", {100000, 100000}}}, {{"contacts", no_depth}}),
            "resolution");
  EXPECT_EQ(error_param("pattern.scratches", {{"resolution", {8, 8}}}, {{"direction", small}}), "<no error>");
}
