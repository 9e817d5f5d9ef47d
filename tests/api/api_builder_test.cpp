// A graph built in code is the graph its JSON twin describes: the same document, the same validation,
// the same cache keys.
#include <gtest/gtest.h>

#include "api_support.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

// graphs/wear_mesh.json, written in code.
GraphBuilder wear_mesh_in_code(const fs::path& dir) {
  GraphBuilder b(dir, "wear_mesh (code)");
  b.describe(
      "Wear on the part itself, no UVs needed: the default job's contacts shared among the scratchee's "
      "vertices "
      "by barycentric weights (contacts, depth and Archard wear per vertex), written as wear_mesh.glb with "
      "_CONTACTS, _DEPTH and _WEAR vertex attributes and COLOR_0 heat colours.");
  b.parameter("scene", "builtin:pendulum", {"scene.source"},
              "builtin:pendulum, builtin:robot or a scene file (.gltf .glb .fbx .dae .obj, name.####.obj)");
  b.parameter(
      "scratcher", "arm", {"sample.scratcher"},
      "part(s) that scratch: object name or glob (Maya namespaces ignored), material:NAME, mesh:NAME, "
      "primitive:MESH/INDEX or joint:NAME; a list for several");
  b.parameter("scratchee", "plate", {"sample.scratchee"},
              "the part that gets scratched (selectors as for scratcher)");
  b.parameter("frames", "auto", {"sample.frames"},
              "[first, last] inclusive, in the scene's frame numbering; auto = the animation's own range");
  b.parameter("substeps", 1, {"sample.substeps"}, "samples per frame", {{"min", 1}});
  b.parameter("sampling", "surface", {"sample.sampling"},
              "vertices (the thesis) or points spread evenly over the scratcher's surface",
              {{"enum", {"vertices", "surface"}}});
  b.parameter(
      "threshold", 1.5, {"contacts.threshold", "sample.threshold"},
      "max scratcher-to-surface distance: scene units, or a length with a unit (\"2mm\", \"0.5cm\") in "
      "the unit the scene file declares; surface points are spaced at a sixteenth of it",
      {{"min", 0}});
  b.parameter("color_by", "wear", {"write_wear.color_by"}, "what the vertex colours show",
              {{"enum", {"contacts", "depth", "wear"}}});
  NodeRef scene = b.add("scene.load", {{"source", "builtin:pendulum"}});
  EXPECT_EQ(scene.id, "load");  // the type's last word
  scene = b.add("scene.load", {{"source", "builtin:pendulum"}}, "scene");
  NodeRef sample = b.add("animation.sample", json::object(), "sample");
  b.document(sample, "as in scratch_default.json");
  b.connect(scene, sample);  // its first input: scene
  NodeRef contacts = b.add("proximity.filter", json::object(), "contacts");
  b.connect(sample, contacts);
  NodeRef write = b.add("wear.write_glb", {{"path", "wear_mesh.glb"}}, "write_wear");
  b.connect(sample, write, "samples");
  b.connect(contacts.out("contacts"), write, "contacts");
  b.output(write);
  return b;
}

TEST(ApiBuilder, BuildsTheTwinOfAShippedGraph) {
  TempDir tmp;
  const fs::path file = fs::path(TEXGRAPH_SOURCE_DIR) / "graphs" / "wear_mesh.json";
  GraphBuilder b = wear_mesh_in_code(tmp.path());
  json code = b.to_json();
  code["nodes"].erase("load");  // the one added to check the default id
  json twin = json::parse(read_text(file));
  EXPECT_EQ(code, twin) << "code:\n" << code.dump(2) << "\nfile:\n" << twin.dump(2);

  // Resolved, both give every node the same cache key part.
  Graph from_code = Graph::load_string(code.dump(), tmp.path(), "code");
  Graph from_file = Graph::load_file(file);
  ResolvedGraph a = from_code.resolve(tmp.path() / "out"), f = from_file.resolve(tmp.path() / "out");
  ASSERT_EQ(a.topo_order, f.topo_order);
  for (auto& [id, n] : f.nodes) {
    EXPECT_EQ(a.nodes.at(id).local_key.lo, n.local_key.lo) << id;
    EXPECT_EQ(a.nodes.at(id).local_key.hi, n.local_key.hi) << id;
  }
}

TEST(ApiBuilder, ValidatesLikeAGraphFile) {
  TempDir tmp;
  GraphBuilder b(tmp.path(), "built");
  NodeRef grad = b.add("util.gradient", {{"resolution", {4, 4}}, {"chanels", 1}});
  NodeRef box = b.add("filter.box", {{"radius", -1}});
  b.connect(grad, box);
  b.connect(grad, b.add("filter.box"), "imag");  // unknown port: reported by build()
  try {
    b.build().resolve(tmp.path() / "out");
    FAIL() << "the problems were accepted";
  } catch (const GraphError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("node 'gradient' param 'chanels'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'channels'"), std::string::npos) << m;
    EXPECT_NE(m.find("node 'box' param 'radius'"), std::string::npos) << m;
    EXPECT_NE(m.find("imag"), std::string::npos) << m;
  }
  EXPECT_THROW(b.add("filter.box", json::object(), "box"), GraphError);  // id taken
  EXPECT_THROW(b.add("filter.box", json::object(), "not an id"), GraphError);
  EXPECT_THROW(b.connect(grad, box), GraphError);  // box's image input is connected already
}

TEST(ApiBuilder, EvaluatesLikeItsJson) {
  TempDir tmp;
  GraphBuilder b(tmp.path());
  NodeRef a = b.add("util.sleep", {{"ms", 0}, {"add", 2}});
  NodeRef c = b.add("util.sleep", {{"ms", 0}, {"add", 3}});
  NodeRef sum = b.add("math.add", {{"offset", 10}});
  b.connect(a, sum);
  b.connect(c, sum);  // a multi input collects both
  EXPECT_EQ(b.to_json()["nodes"]["add"]["inputs"]["values"], ParamValue({"sleep", "sleep_2"}));
  EvalResult r = Evaluator(memory_only()).evaluate(b.build().resolve(tmp.path() / "out"));
  EXPECT_EQ(std::dynamic_pointer_cast<const Number>(r.value("add"))->value, 15.0);
}

}  // namespace
