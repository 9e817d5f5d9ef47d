#include "texgraph/json_value.h"

TEXGRAPH_BEGIN_NAMESPACE

bool JsonValue::serialize(std::ostream& out) const {
  io::write_string(out, doc.dump());
  return true;
}

ValuePtr JsonValue::read(std::istream& in) {
  return std::make_shared<JsonValue>(nlohmann::json::parse(io::read_string(in, size_t(1) << 28)));
}

std::string JsonValue::summary() const {
  std::string s = doc.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

TEXGRAPH_REGISTER_VALUE("json", &JsonValue::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
