// Every validation error of a graph file (docs/graph-format.md): each is reported with file, node, param or
// port and a JSON pointer, all problems of a graph are collected, and nothing is computed.
#include <gtest/gtest.h>

#include <sstream>

#include "support.h"
#include "texgraph/export.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
using texgraph::Diagnostic;
using texgraph::Graph;
using texgraph::GraphError;

// Loads and resolves `doc`; returns the diagnostics (empty if the graph is valid).
std::vector<Diagnostic> problems(const json& doc, const TempDir& dir) {
  try {
    load(doc, dir.path()).resolve(dir / "out");
  } catch (const GraphError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string all_messages(const std::vector<Diagnostic>& d) {
  std::string s;
  for (auto& x : d) s += x.format() + "\n";
  return s;
}

TEST(Validation, MalformedJsonReportsLineAndColumn) {
  TempDir dir;
  // The second comma on line 4 is column 36 (counted by hand: 4 spaces, "a": {, "type": "const.number" ,,).
  std::string text =
      "{\n"
      "  \"texgraph\": 1,\n"
      "  \"nodes\": {\n"
      "    \"a\": { \"type\": \"const.number\" ,, }\n"
      "  }\n"
      "}\n";
  auto file = dir / "broken.json";
  write_text(file, text);
  auto d = graph_errors([&] { Graph::load_file(file); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, file.string());
  EXPECT_NE(d[0].message.find("line 4, column 36"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].format().find(file.string()), std::string::npos);
}

TEST(Validation, TruncatedJsonReportsTheEnd) {
  TempDir dir;
  auto d = graph_errors([&] { Graph::load_string("{\n  \"texgraph\": 1,\n", dir.path(), "cut.json"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "cut.json");
  EXPECT_NE(d[0].message.find("line 3"), std::string::npos) << d[0].message;
}

TEST(Validation, MissingGraphFileIsAGraphError) {
  TempDir dir;
  auto d = graph_errors([&] { Graph::load_file(dir / "absent.json"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("cannot read"), std::string::npos);
}

TEST(Validation, NewerFormatVersionIsRefused) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}}}});
  doc["texgraph"] = 2;
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/texgraph");
  EXPECT_NE(d[0].message.find("format version 2 is newer"), std::string::npos) << d[0].message;
}

TEST(Validation, MissingFormatVersionIsRefused) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}}}});
  doc.erase("texgraph");
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/texgraph");
}

TEST(Validation, UnknownTopLevelKeySuggestsName) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}}}});
  doc["output"] = {"a"};
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "test.json");
  EXPECT_EQ(d[0].pointer, "/output");
  EXPECT_NE(d[0].message.find("unknown top-level key 'output' (did you mean 'outputs'?)"), std::string::npos)
      << d[0].message;
}

TEST(Validation, UnknownNodeKeySuggestsName) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}, {"param", {{"value", 1}}}}}});
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].node, "a");
  EXPECT_EQ(d[0].pointer, "/nodes/a/param");
  EXPECT_NE(d[0].message.find("(did you mean 'params'?)"), std::string::npos) << d[0].message;
}

TEST(Validation, UnknownParameterKeySuggestsName) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}}}});
  doc["parameters"] = {{"v", {{"default", 1}, {"binds", {"a.value"}}}}};
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/parameters/v/binds");
  EXPECT_NE(d[0].message.find("(did you mean 'bind'?)"), std::string::npos) << d[0].message;
}

TEST(Validation, UnderscoreKeysAreFreeForComments) {
  TempDir dir;
  json doc = graph_doc({{"a",
                         {{"type", "const.number"},
                          {"_comment", "a node comment"},
                          {"params", {{"value", 2}, {"_why", "param comment"}}}}},
                        {"b", {{"type", "math.add"}, {"inputs", {{"values", "a"}, {"_note", "x"}}}}}});
  doc["_comment"] = "top-level comment";
  doc["_editor"] = {{"x", 1}};
  doc["parameters"] = {{"v", {{"default", 3}, {"bind", {"a.value"}}, {"_ui", "slider"}}}, {"_group", "free"}};
  EXPECT_TRUE(problems(doc, dir).empty()) << all_messages(problems(doc, dir));
  texgraph::Evaluator ev({.use_disk = false});
  auto r = ev.evaluate(load(doc, dir.path()).resolve(dir / "out"), {});
  EXPECT_EQ(number(r, "b"), 3.0);  // the parameter's default reached a.value
}

TEST(Validation, BadNodeIdIsRefused) {
  TempDir dir;
  auto d = graph_errors([&] { load(graph_doc({{"2bad", {{"type", "const.number"}}}}), dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/nodes/2bad");
}

TEST(Validation, UnknownTypeSuggestsName) {
  TempDir dir;
  auto d = problems(graph_doc({{"a", {{"type", "math.ad"}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "a");
  EXPECT_EQ(d[0].pointer, "/nodes/a/type");
  EXPECT_NE(d[0].message.find("unknown node type 'math.ad' (did you mean 'math.add'?)"), std::string::npos)
      << d[0].message;
}

TEST(Validation, MissingTypeIsReported) {
  TempDir dir;
  auto d = graph_errors([&] { load(graph_doc({{"a", {{"params", json::object()}}}}), dir.path()); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/nodes/a/type");
}

TEST(Validation, UnknownParamSuggestsName) {
  TempDir dir;
  auto d = problems(graph_doc({{"n", {{"type", "const.number"}, {"params", {{"valeu", 1}}}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].file, "test.json");
  EXPECT_EQ(d[0].node, "n");
  EXPECT_EQ(d[0].param, "valeu");
  EXPECT_EQ(d[0].pointer, "/nodes/n/params/valeu");
  // The one-line form graphrun prints (errors.h): file, node, param, pointer, message.
  EXPECT_EQ(d[0].format(),
            "test.json: node 'n' param 'valeu' (/nodes/n/params/valeu): const.number has no param 'valeu' "
            "(did you mean 'value'?)");
}

TEST(Validation, UnknownParamFarFromAnyNameListsTheParams) {
  TempDir dir;
  auto d = problems(graph_doc({{"s", {{"type", "util.sleep"}, {"params", {{"duration", 1}}}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_NE(d[0].message.find("params: ms, add"), std::string::npos) << d[0].message;
}

TEST(Validation, MissingRequiredParam) {
  TempDir dir;
  auto d = problems(graph_doc({{"r", {{"type", "util.read_number"}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "r");
  EXPECT_EQ(d[0].param, "path");
  EXPECT_EQ(d[0].pointer, "/nodes/r/params");
  EXPECT_NE(d[0].message.find("required param 'path' is missing"), std::string::npos);
}

TEST(Validation, WrongParamTypes) {
  TempDir dir;
  auto d = problems(graph_doc({{"n", {{"type", "const.number"}, {"params", {{"value", "abc"}}}}},
                               {"s", {{"type", "util.sleep"}, {"params", {{"ms", 2.5}}}}},
                               {"i", {{"type", "util.image"}, {"params", {{"width", true}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 3u) << all_messages(d);
  std::map<std::string, Diagnostic> by_node;
  for (auto& x : d) by_node[x.node] = x;
  EXPECT_EQ(by_node["n"].pointer, "/nodes/n/params/value");
  EXPECT_NE(by_node["n"].message.find("expected a number, got a string \"abc\""), std::string::npos);
  EXPECT_EQ(by_node["s"].param, "ms");
  EXPECT_NE(by_node["s"].message.find("expected an integer, got a number 2.5"), std::string::npos);
  EXPECT_EQ(by_node["i"].param, "width");
  EXPECT_NE(by_node["i"].message.find("expected an integer, got a boolean"), std::string::npos);
}

TEST(Validation, IntegralFloatIsAcceptedForAnIntParam) {
  TempDir dir;
  EXPECT_TRUE(problems(graph_doc({{"s", {{"type", "util.sleep"}, {"params", {{"ms", 3.0}}}}}}), dir).empty());
}

TEST(Validation, OutOfRangeParams) {
  TempDir dir;
  auto d = problems(graph_doc({{"s", {{"type", "util.sleep"}, {"params", {{"ms", -1}}}}},
                               {"i", {{"type", "util.image"}, {"params", {{"channels", 5}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 2u) << all_messages(d);
  std::map<std::string, Diagnostic> by_node;
  for (auto& x : d) by_node[x.node] = x;
  EXPECT_EQ(by_node["s"].pointer, "/nodes/s/params/ms");
  EXPECT_NE(by_node["s"].message.find("-1 is below the minimum 0"), std::string::npos)
      << by_node["s"].message;
  EXPECT_EQ(by_node["i"].pointer, "/nodes/i/params/channels");
  EXPECT_NE(by_node["i"].message.find("5 is above the maximum 4"), std::string::npos) << by_node["i"].message;
}

TEST(Validation, UnconnectedRequiredInput) {
  TempDir dir;
  auto d = problems(graph_doc({{"w", {{"type", "util.write_number"}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "w");
  EXPECT_EQ(d[0].param, "in");
  EXPECT_EQ(d[0].pointer, "/nodes/w/inputs/in");
  EXPECT_NE(d[0].message.find("required input 'in' (number) is not connected"), std::string::npos);
}

TEST(Validation, PortTypeMismatch) {
  TempDir dir;
  auto d = problems(graph_doc({{"img", {{"type", "util.image"}}},
                               {"s", {{"type", "util.sleep"}, {"inputs", {{"in", "img"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "s");
  EXPECT_EQ(d[0].param, "in");
  EXPECT_EQ(d[0].pointer, "/nodes/s/inputs/in");
  EXPECT_NE(d[0].message.find("input 'in' expects number, but 'img.image' gives image"), std::string::npos)
      << d[0].message;
}

TEST(Validation, InputFromMissingNodeSuggestsName) {
  TempDir dir;
  auto d = problems(graph_doc({{"source", {{"type", "const.number"}}},
                               {"s", {{"type", "util.sleep"}, {"inputs", {{"in", "sourc"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "s");
  EXPECT_EQ(d[0].param, "in");
  EXPECT_EQ(d[0].pointer, "/nodes/s/inputs/in");
  EXPECT_NE(d[0].message.find("missing node 'sourc' (did you mean 'source'?)"), std::string::npos)
      << d[0].message;
}

TEST(Validation, InputFromMissingPortListsOutputs) {
  TempDir dir;
  auto d = problems(graph_doc({{"a", {{"type", "util.sleep"}}},
                               {"s", {{"type", "util.sleep"}, {"inputs", {{"in", "a.result"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "s");
  EXPECT_EQ(d[0].pointer, "/nodes/s/inputs/in");
  EXPECT_NE(d[0].message.find("node 'a' (util.sleep) has no output 'result'; outputs: out"),
            std::string::npos)
      << d[0].message;
}

TEST(Validation, UnknownInputPortSuggestsName) {
  TempDir dir;
  auto d = problems(graph_doc({{"a", {{"type", "util.sleep"}}},
                               {"s", {{"type", "util.sleep"}, {"inputs", {{"inn", "a"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].pointer, "/nodes/s/inputs/inn");
  EXPECT_NE(d[0].message.find("util.sleep has no input 'inn' (did you mean 'in'?)"), std::string::npos)
      << d[0].message;
}

TEST(Validation, SeveralSourcesOnASinglePort) {
  TempDir dir;
  auto d = problems(graph_doc({{"a", {{"type", "util.sleep"}}},
                               {"b", {{"type", "util.sleep"}}},
                               {"s", {{"type", "util.sleep"}, {"inputs", {{"in", {"a", "b"}}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_NE(d[0].message.find("takes one source, got 2"), std::string::npos) << d[0].message;
}

TEST(Validation, OutputNamesMissingNode) {
  TempDir dir;
  auto d = graph_errors([&] {
    load(graph_doc({{"alpha", {{"type", "const.number"}}}}, {"alpa"}), dir.path());
  });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/outputs/0");
  EXPECT_NE(d[0].message.find("(did you mean 'alpha'?)"), std::string::npos) << d[0].message;
}

// The printed cycle must be a real one: each name feeds the next, and it ends where it starts.
void expect_real_cycle(const std::string& message, const std::set<std::pair<std::string, std::string>>& edges,
                       size_t length) {
  auto at = message.find("cycle: ");
  ASSERT_NE(at, std::string::npos) << message;
  std::string rest = message.substr(at + 7);
  rest = rest.substr(0, rest.find(" ("));
  std::vector<std::string> names;
  for (size_t pos = 0;;) {
    size_t arrow = rest.find(" -> ", pos);
    names.push_back(rest.substr(pos, arrow == std::string::npos ? std::string::npos : arrow - pos));
    if (arrow == std::string::npos) break;
    pos = arrow + 4;
  }
  ASSERT_EQ(names.size(), length + 1) << message;
  EXPECT_EQ(names.front(), names.back()) << message;
  for (size_t i = 0; i + 1 < names.size(); ++i)
    EXPECT_TRUE(edges.count({names[i], names[i + 1]})) << names[i] << " does not feed " << names[i + 1];
}

TEST(Validation, CycleIsPrinted) {
  TempDir dir;
  // Data flows a -> b -> c -> a; d hangs off the cycle and must not appear in it.
  auto d = problems(graph_doc({{"a", {{"type", "util.sleep"}, {"inputs", {{"in", "c"}}}}},
                               {"b", {{"type", "util.sleep"}, {"inputs", {{"in", "a"}}}}},
                               {"c", {{"type", "util.sleep"}, {"inputs", {{"in", "b"}}}}},
                               {"d", {{"type", "util.sleep"}, {"inputs", {{"in", "c"}}}}}},
                              {"d"}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  expect_real_cycle(d[0].message, {{"a", "b"}, {"b", "c"}, {"c", "a"}}, 3);
  EXPECT_FALSE(d[0].node.empty());
  EXPECT_EQ(d[0].pointer, "/nodes/" + d[0].node + "/inputs");
}

TEST(Validation, SelfLoopIsACycle) {
  TempDir dir;
  auto d = problems(graph_doc({{"a", {{"type", "math.add"}, {"inputs", {{"values", {"a"}}}}}}}, {"a"}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  expect_real_cycle(d[0].message, {{"a", "a"}}, 1);
}

TEST(Validation, InputFileMustExist) {
  TempDir dir;
  auto d = problems(graph_doc({{"r", {{"type", "util.read_number"}, {"params", {{"path", "missing.txt"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].pointer, "/nodes/r/params/path");
  // Relative input paths resolve against the graph file's folder.
  EXPECT_NE(d[0].message.find((dir / "missing.txt").string()), std::string::npos) << d[0].message;
}

// test.pattern_read: an InputPath whose values with "%d" in them are patterns (several files).
const bool pattern_type_registered = [] {
  texgraph::NodeSpec s;
  s.type = "test.pattern_read";
  s.doc = "Reads nothing; its path may be a pattern (a test node).";
  s.outputs = {{"out", "number", "0"}};
  s.params = {{"path", texgraph::ParamType::InputPath, json(), "a file, or a pattern with %d"}};
  s.params[0].is_pattern = [](const std::string& v) { return v.find("%d") != std::string::npos; };
  texgraph::register_node_type(
      s, [](texgraph::ComputeContext& ctx) { ctx.set_output("out", std::make_shared<texgraph::Number>(0)); },
      {.salt = "test.pattern_read 1"});
  return true;
}();

// A value the param calls a pattern is the node's to check; any other value must name a file.
TEST(Validation, PatternPathsAreTheNodesToCheck) {
  TempDir dir;
  auto read = [&](const std::string& path) {
    return problems(graph_doc({{"r", {{"type", "test.pattern_read"}, {"params", {{"path", path}}}}}}), dir);
  };
  EXPECT_TRUE(read("frame.%d.obj").empty());
  auto d = read("frame.1.obj");
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].param, "path");
  EXPECT_NE(d[0].message.find("file not found"), std::string::npos) << d[0].message;
  // Without a predicate, '#' and <UDIM> are file names like any other.
  auto plain =
      problems(graph_doc({{"r", {{"type", "util.read_number"}, {"params", {{"path", "n.####.txt"}}}}}}), dir);
  EXPECT_EQ(plain.size(), 1u) << all_messages(plain);
}

TEST(Validation, OutputPathMustStayInsideOut) {
  TempDir dir;
  json doc = graph_doc({{"n", {{"type", "const.number"}}},
                        {"w",
                         {{"type", "util.write_number"},
                          {"inputs", {{"in", "n"}}},
                          {"params", {{"path", "../escape.txt"}}}}}});
  auto d = problems(doc, dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].pointer, "/nodes/w/params/path");
  EXPECT_NE(d[0].message.find("--allow-outside-out"), std::string::npos);
  EXPECT_NO_THROW(load(doc, dir.path()).resolve(dir / "out", /*allow_outside_out=*/true));
}

// --set: a graph with one exposed parameter bound to a float param.
json graph_with_parameter() {
  json doc = graph_doc(
      {{"a", {{"type", "const.number"}}}, {"b", {{"type", "math.add"}, {"inputs", {{"values", "a"}}}}}});
  doc["parameters"] = {{"threshold", {{"default", 1.5}, {"bind", {"a.value"}}, {"min", 0}, {"max", 10}}}};
  return doc;
}

TEST(Validation, SetUnknownParameterSuggestsName) {
  TempDir dir;
  Graph g = load(graph_with_parameter(), dir.path());
  auto d = graph_errors([&] { g.set_assignment("treshold=2"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "--set");
  EXPECT_EQ(d[0].param, "treshold");
  EXPECT_NE(d[0].message.find("(did you mean 'threshold'?)"), std::string::npos) << d[0].message;
}

TEST(Validation, SetUnknownNodeSuggestsName) {
  TempDir dir;
  Graph g = load(graph_with_parameter(), dir.path());
  auto d = graph_errors([&] { g.set_assignment("bb.offset=2"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].node, "bb");
  EXPECT_NE(d[0].message.find("(did you mean 'b'?)"), std::string::npos) << d[0].message;
}

TEST(Validation, SetUnknownNodeParamSuggestsName) {
  TempDir dir;
  Graph g = load(graph_with_parameter(), dir.path());
  g.set_assignment("b.ofset=2");
  auto d = graph_errors([&] { g.resolve(dir / "out"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "--set");
  EXPECT_EQ(d[0].node, "b");
  EXPECT_EQ(d[0].param, "ofset");
  EXPECT_NE(d[0].message.find("(did you mean 'offset'?)"), std::string::npos) << d[0].message;
}

TEST(Validation, SetBadValues) {
  TempDir dir;
  {
    Graph g = load(graph_with_parameter(), dir.path());
    g.set_assignment("threshold=abc");  // not JSON: taken as the string "abc"
    auto d = graph_errors([&] { g.resolve(dir / "out"); });
    ASSERT_GE(d.size(), 1u);
    EXPECT_EQ(d.back().file, "--set");
    EXPECT_EQ(d.back().node, "a");
    EXPECT_EQ(d.back().param, "value");
    EXPECT_NE(d.back().message.find("expected a number, got a string \"abc\""), std::string::npos)
        << all_messages(d);
  }
  {
    Graph g = load(graph_with_parameter(), dir.path());
    g.set_assignment("threshold=11");
    auto d = graph_errors([&] { g.resolve(dir / "out"); });
    ASSERT_EQ(d.size(), 1u) << all_messages(d);
    EXPECT_EQ(d[0].param, "threshold");
    EXPECT_NE(d[0].message.find("outside [0, 10]"), std::string::npos) << d[0].message;
  }
  {
    Graph g = load(graph_with_parameter(), dir.path());
    g.set_assignment("b.offset=[1,2]");
    auto d = graph_errors([&] { g.resolve(dir / "out"); });
    ASSERT_EQ(d.size(), 1u) << all_messages(d);
    EXPECT_EQ(d[0].file, "--set");
    EXPECT_EQ(d[0].param, "offset");
  }
  {
    Graph g = load(graph_with_parameter(), dir.path());
    auto d = graph_errors([&] { g.set_assignment("threshold"); });
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NE(d[0].message.find("is not NAME=VALUE"), std::string::npos) << d[0].message;
  }
}

TEST(Validation, SetValuesAreJsonOrBareStrings) {
  EXPECT_EQ(Graph::parse_set_value("2.5"), texgraph::ParamValue(2.5));
  EXPECT_EQ(Graph::parse_set_value("[1, 2]"), texgraph::ParamValue::array({1, 2}));
  EXPECT_EQ(Graph::parse_set_value("robot.glb"), texgraph::ParamValue("robot.glb"));
  EXPECT_EQ(Graph::parse_set_value("\"quoted\""), texgraph::ParamValue("quoted"));
}

TEST(Validation, SetReachesParamThroughParameterAndDirectly) {
  TempDir dir;
  Graph g = load(graph_with_parameter(), dir.path());
  g.set_assignment("threshold=4");
  g.set_assignment("b.offset=0.25");
  texgraph::Evaluator ev({.use_disk = false});
  EXPECT_EQ(number(ev.evaluate(g.resolve(dir / "out")), "b"), 4.25);
}

TEST(Validation, ParameterBindingToMissingNode) {
  TempDir dir;
  json doc = graph_with_parameter();
  doc["parameters"]["threshold"]["bind"] = {"a.value", "zz.value"};
  auto d = problems(doc, dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].pointer, "/parameters/threshold/bind/1");
  EXPECT_EQ(d[0].node, "zz");
}

TEST(Validation, EveryProblemIsReported) {
  TempDir dir;
  // Three distinct problems in three nodes: an unknown param, a value out of range, a missing source.
  auto d = problems(graph_doc({{"a", {{"type", "const.number"}, {"params", {{"valeu", 1}}}}},
                               {"b", {{"type", "util.sleep"}, {"params", {{"ms", -5}}}}},
                               {"c", {{"type", "util.sleep"}, {"inputs", {{"in", "nowhere"}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 3u) << all_messages(d);
  std::set<std::string> pointers;
  for (auto& x : d) pointers.insert(x.pointer);
  EXPECT_EQ(pointers,
            (std::set<std::string>{"/nodes/a/params/valeu", "/nodes/b/params/ms", "/nodes/c/inputs/in"}));
}

TEST(Validation, EveryStructuralProblemIsReported) {
  TempDir dir;
  json doc = graph_doc(
      {{"a", {{"type", "const.number"}, {"parms", json::object()}}}, {"9x", {{"type", "math.add"}}}});
  doc["ouputs"] = {"a"};
  auto d = graph_errors([&] { load(doc, dir.path()); });
  ASSERT_EQ(d.size(), 3u) << all_messages(d);
  std::set<std::string> pointers;
  for (auto& x : d) pointers.insert(x.pointer);
  EXPECT_EQ(pointers, (std::set<std::string>{"/ouputs", "/nodes/a/parms", "/nodes/9x"}));
}

TEST(Validation, GraphErrorMessageHoldsEveryDiagnostic) {
  TempDir dir;
  try {
    load(graph_doc({{"a", {{"type", "const.number"}, {"params", {{"valeu", 1}}}}},
                    {"b", {{"type", "util.sleep"}, {"params", {{"ms", -5}}}}}}),
         dir.path())
        .resolve(dir / "out");
    FAIL() << "expected a GraphError";
  } catch (const GraphError& e) {
    std::string what = e.what();
    EXPECT_EQ(what, e.diagnostics()[0].format() + "\n" + e.diagnostics()[1].format());
  }
}

TEST(Validation, GraphWithoutOutputsNeedsOne) {
  TempDir dir;
  // Every node with no consumers is an output; a two-node cycle has none.
  auto d = problems(graph_doc({{"a", {{"type", "util.sleep"}, {"inputs", {{"in", "b"}}}}},
                               {"b", {{"type", "util.sleep"}, {"inputs", {{"in", "a"}}}}}}),
                    dir);
  ASSERT_GE(d.size(), 1u);
}

TEST(Validation, DefaultOutputsAreTheNodesWithoutConsumers) {
  TempDir dir;
  Graph g = load(graph_doc({{"a", {{"type", "const.number"}}},
                            {"b", {{"type", "math.add"}, {"inputs", {{"values", "a"}}}}},
                            {"c", {{"type", "const.number"}}}}),
                 dir.path());
  auto outs = g.outputs();
  std::sort(outs.begin(), outs.end());
  EXPECT_EQ(outs, (std::vector<std::string>{"b", "c"}));
}

// A key holding '/' or '~' still points at itself (RFC 6901 section 3: "~0" and "~1").
TEST(Validation, PointerEscapesSlashAndTilde) {
  TempDir dir;
  auto d = problems(graph_doc({{"n", {{"type", "const.number"}, {"params", {{"a/b~c", 1}}}}}}), dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].pointer, "/nodes/n/params/a~1b~0c");  // RFC 6901
}

// A misspelt node key (structural) does not hide the problems resolve() finds in the rest of the graph.
TEST(Validation, StructuralAndSemanticProblemsAreReportedTogether) {
  TempDir dir;
  json doc = graph_doc({{"a", {{"type", "const.number"}, {"parms", json::object()}}},
                        {"b", {{"type", "util.sleep"}, {"params", {{"ms", -5}}}}},
                        {"c", {{"type", "util.sleep"}, {"inputs", {{"in", "nowhere"}}}}}});
  auto d = problems(doc, dir);
  EXPECT_EQ(d.size(), 3u) << all_messages(d);
}

}  // namespace

namespace {

// test.range: a node whose params are checked together (first <= last), as animation.sample checks frames.
texgraph::NodeSpec range_spec() {
  return {
      .type = "test.range",
      .doc = "Test node: refuses a reversed [first, last] before anything runs.",
      .outputs = {{.name = "out", .type = "number", .doc = "last - first"}},
      .params = {{.name = "span",
                  .type = texgraph::ParamType::IntPair,
                  .default_value = json::array({1, 2}),
                  .doc = "[first, last]"}},
      .cache = texgraph::CachePolicy::None,
      .check_params =
          [](const texgraph::ParamView& p) {
            auto [first, last] = p.get_int_pair("span");
            if (first > last) throw texgraph::NodeError("span", "first must not be after last");
          },
  };
}
void range_compute(texgraph::ComputeContext& ctx) {
  auto [first, last] = ctx.params().get_int_pair("span");
  ctx.set_output("out", std::make_shared<texgraph::Number>(double(last - first)));
}
TEXGRAPH_REGISTER_NODE(range_spec(), range_compute);

TEST(Validation, ParamsCheckedTogetherAreGraphErrorsWithTheirPointer) {
  TempDir dir;
  auto d = problems(graph_doc({{"r", {{"type", "test.range"}, {"params", {{"span", {5, 4}}}}}},
                               {"ok", {{"type", "test.range"}, {"params", {{"span", {4, 5}}}}}}}),
                    dir);
  ASSERT_EQ(d.size(), 1u) << all_messages(d);
  EXPECT_EQ(d[0].node, "r");
  EXPECT_EQ(d[0].param, "span");
  EXPECT_EQ(d[0].pointer, "/nodes/r/params/span");
  EXPECT_NE(d[0].message.find("first must not be after last"), std::string::npos) << d[0].message;
}

TEST(Validation, ParamsCheckedTogetherSeeValuesFromSet) {
  TempDir dir;
  auto g = load(graph_doc({{"r", {{"type", "test.range"}}}}), dir.path());
  g.set("r.span", json::array({9, 1}));
  auto d = graph_errors([&] { g.resolve(dir / "out"); });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, g.file());  // set through the API: reported against the graph, not a CLI option
  EXPECT_EQ(d[0].param, "span");
  g.set_assignment("r.span=[9, 1]");  // graphrun's --set
  auto cli = graph_errors([&] { g.resolve(dir / "out"); });
  ASSERT_EQ(cli.size(), 1u);
  EXPECT_EQ(cli[0].file, "--set");
}

}  // namespace

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// Node docs as tables and lists show them: the first sentence, not cut inside an abbreviation or
// brackets (sentences written by hand for the expected values).
TEST(FirstSentence, EndsAtAFullStopNotAtAnAbbreviation) {
  EXPECT_EQ(first_sentence("Smooths. Then more."), "Smooths.");
  EXPECT_EQ(first_sentence("Reads (e.g. a file). Else."), "Reads (e.g. a file).");
  EXPECT_EQ(first_sentence("Weights e.g. these ones. Else."), "Weights e.g. these ones.");
  EXPECT_EQ(first_sentence("Luminance (Rec. 709 weights), clamped. Light is high."),
            "Luminance (Rec. 709 weights), clamped.");
  EXPECT_EQ(first_sentence("Frames arm.####.obj at 1.5 units. More."), "Frames arm.####.obj at 1.5 units.");
  EXPECT_EQ(first_sentence("No full stop"), "No full stop");
  EXPECT_EQ(first_sentence("Ends here."), "Ends here.");
}

}  // namespace
TEXGRAPH_END_NAMESPACE  // namespace texgraph
