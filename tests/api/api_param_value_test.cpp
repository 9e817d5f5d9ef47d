// ParamValue, the public headers' param type: literals and braced lists read as nlohmann::json reads them,
// dump() writes nlohmann's text, conversions keep every kind, and cache keys are those the nlohmann-based
// runtime made.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace {

using texgraph::ParamValue;

TEST(ApiParamValue, LiteralsAndBracedListsReadAsNlohmannReadsThem) {
  // Expected texts written by hand, and checked against nlohmann::json built from the same literals.
  const ParamValue object = {{"sigma", 2}, {"mode", "box"}};
  EXPECT_EQ(object.dump(), R"({"mode":"box","sigma":2})");
  EXPECT_EQ(object.dump(), nlohmann::json({{"sigma", 2}, {"mode", "box"}}).dump());
  const ParamValue pair_list = {"a", 1};
  EXPECT_EQ(pair_list.dump(), R"(["a",1])");
  EXPECT_EQ(ParamValue({1024, 1024}).dump(), "[1024,1024]");
  EXPECT_EQ(ParamValue::array({{"a", 1}}).dump(), nlohmann::json::array({{"a", 1}}).dump());
  EXPECT_EQ(ParamValue(2.0).dump(), "2.0");
  EXPECT_EQ(ParamValue(0.1).dump(), nlohmann::json(0.1).dump());
  EXPECT_EQ(ParamValue(-3).dump(), "-3");
  EXPECT_EQ(ParamValue(uint64_t(18446744073709551615u)).dump(), "18446744073709551615");
  EXPECT_EQ(ParamValue("t\"ab\n").dump(), R"("t\"ab\n")");
  EXPECT_EQ(ParamValue(true).dump(), "true");
  EXPECT_EQ(ParamValue().dump(), "null");
  EXPECT_EQ(ParamValue(std::vector<std::string>{"x", "y"}).dump(), R"(["x","y"])");
  EXPECT_EQ(object.dump(2), nlohmann::json({{"sigma", 2}, {"mode", "box"}}).dump(2));
}

TEST(ApiParamValue, ConversionsKeepKindsKeysAndText) {
  const char* texts[] = {
      R"({"z": [1, -2, 3.25e10, true, null, "é"], "a": {"b": 18446744073709551615, "c": 1e-300}})",
      R"([0, 0.0, -0.0, 1.5, 9007199254740993, -9223372036854775808, [], {}])",
      R"("bare")",
      "null",
  };
  for (const char* text : texts) {
    const nlohmann::json j = nlohmann::json::parse(text);
    const ParamValue v = texgraph::to_param_value(j);
    EXPECT_EQ(v.dump(), j.dump()) << text;
    EXPECT_EQ(v.dump(4), j.dump(4)) << text;
    const nlohmann::json back = texgraph::to_json(v);
    EXPECT_EQ(back, j) << text;
    EXPECT_EQ(back.dump(), j.dump()) << text;
    EXPECT_EQ(ParamValue::parse(text).dump(), j.dump()) << text;
    const nlohmann::json via_adl = v;  // nlohmann's own conversion, through the hooks in texgraph/json.h
    EXPECT_EQ(via_adl, j) << text;
    EXPECT_EQ(j.get<ParamValue>(), v) << text;
  }
  const ParamValue v = ParamValue::parse(R"({"u": 18446744073709551615, "i": -1, "f": 1.0})");
  EXPECT_EQ(texgraph::to_json(v)["u"].type(), nlohmann::json::value_t::number_unsigned);
  EXPECT_EQ(texgraph::to_json(v)["i"].type(), nlohmann::json::value_t::number_integer);
  EXPECT_EQ(texgraph::to_json(v)["f"].type(), nlohmann::json::value_t::number_float);
  EXPECT_THROW(ParamValue::parse("{\"a\": }"), std::invalid_argument);
}

TEST(ApiParamValue, AccessFollowsNlohmannJson) {
  ParamValue v = ParamValue::parse(R"({"res": [64, 32], "t": 2.75, "name": "plate", "on": true})");
  EXPECT_TRUE(v.is_object());
  EXPECT_EQ(v["res"][0].get<int>(), 64);
  EXPECT_EQ(v.at("res").at(1).get<int64_t>(), 32);
  EXPECT_EQ(v["t"].get<int>(), 2);  // numbers convert, truncating, as nlohmann's get does
  EXPECT_DOUBLE_EQ(v["res"][1].get<double>(), 32.0);
  EXPECT_EQ(v["name"].get<std::string>(), "plate");
  EXPECT_TRUE(v["on"].get<bool>());
  EXPECT_TRUE(std::as_const(v)["missing"].is_null());  // reading; the non-const operator[] adds it
  EXPECT_FALSE(v.contains("missing"));
  EXPECT_THROW(v.at("missing"), std::out_of_range);
  EXPECT_THROW(v["res"].at(2), std::out_of_range);
  EXPECT_THROW(v["name"].get<double>(), std::invalid_argument);
  EXPECT_THROW(v["t"].get<std::string>(), std::invalid_argument);
  EXPECT_EQ(v.size(), 4u);
  EXPECT_EQ(ParamValue(3).size(), 1u);
  EXPECT_EQ(ParamValue().size(), 0u);
  // Range-for: an array's elements; a scalar is a range of itself, as nlohmann iterates it.
  std::string seen;
  for (const ParamValue& e : v["res"]) seen += e.dump() + ";";
  for (const ParamValue& e : v["t"]) seen += e.dump() + ";";
  EXPECT_EQ(seen, "64;32;2.75;");
  v["added"] = ParamValue::array();
  v["added"].push_back("x");
  EXPECT_TRUE(v.erase("on"));
  EXPECT_EQ(v.dump(), R"({"added":["x"],"name":"plate","res":[64,32],"t":2.75})");
  EXPECT_EQ(ParamValue(1), ParamValue(1.0));  // numbers compare by value, as in nlohmann::json
  EXPECT_NE(ParamValue(1), ParamValue("1"));
}

// The local keys a host type's nodes got from the runtime whose public headers held nlohmann::json (the
// host identity is the salt, not the build id, so they must not move). Printed by the same graph and
// node type, built against that runtime.
TEST(ApiParamValue, CacheKeysAreThoseOfTheNlohmannRuntime) {
  using namespace texgraph;
  NodeSpec spec{.type = "keytest.echo",
                .version = 3,
                .doc = "d",
                .outputs = {{.name = "value", .type = "number", .doc = "v"}},
                .params = {{.name = "f", .type = ParamType::Float, .default_value = 2.5, .doc = "f"},
                           {.name = "i", .type = ParamType::Int, .default_value = 7, .doc = "i"},
                           {.name = "s", .type = ParamType::String, .default_value = "x", .doc = "s"},
                           {.name = "j", .type = ParamType::Json, .default_value = "auto", .doc = "j"},
                           {.name = "l", .type = ParamType::FloatList, .default_value = 1.0, .doc = "l"}}};
  register_node_type(spec, [](ComputeContext& c) { c.set_output("value", std::make_shared<Number>(1)); },
                     {.salt = "golden"});
  const std::pair<const char*, const char*> cases[] = {
      {R"({"texgraph": 1, "nodes": {"a": {"type": "keytest.echo"}}})", "364b828b7e1b87ead0ec0a4733058d5f"},
      {R"({"texgraph": 1, "nodes": {"a": {"type": "keytest.echo", "params": {"f": 3, "i": 4.0, "s": "é\"q",
          "j": {"z": [1, -2, 3.25e10, true, null], "a": {"b": 18446744073709551615}}, "l": [0.1, 1e-300]}}}})",
       "e43f7969d103b3c9a8782b12f444d05d"},
  };
  for (auto [text, key] : cases) {
    Graph g = Graph::load_string(text, "/tmp");
    EXPECT_EQ(g.resolve("/tmp/out").nodes.at("a").local_key.hex(), key) << text;
  }
}

}  // namespace

TEST(ApiParamValue, PrintsAsItsJsonText) {
  std::ostringstream os;
  os << ParamValue::array({1, "a", nullptr});
  EXPECT_EQ(os.str(), R"([1,"a",null])");
  static_assert(
      !std::is_constructible_v<texgraph::ParamView, ParamValue&&, const texgraph::NodeSpec&, std::string>,
      "a ParamView over a temporary would dangle");
}
