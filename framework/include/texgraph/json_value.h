#pragma once
// A JSON document flowing along an edge: reports, statistics, anything structured and small.
#include "texgraph/json.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

class JsonValue final : public Value {
 public:
  nlohmann::json doc;
  JsonValue() = default;
  explicit JsonValue(nlohmann::json d) : doc(std::move(d)) {}
  std::string type_name() const override { return "json"; }
  size_t byte_size() const override { return doc.dump().size() + sizeof(JsonValue); }
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
