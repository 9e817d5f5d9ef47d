#include "texgraph/param_value.h"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "texgraph/json_value.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

const ParamValue kNull;
const ParamValue::Array kNoElements;
const ParamValue::Object kNoMembers;

[[noreturn]] void wrong_kind(const ParamValue& v, const char* wanted) {
  throw std::invalid_argument(std::string("param value is ") + v.kind_name() + ", not " + wanted);
}

// The first member whose key is not less than `key`.
template <class O>
auto lower_bound_of(O& members, std::string_view key) {
  return std::lower_bound(members.begin(), members.end(), key,
                          [](const ParamValue::Member& m, std::string_view k) { return std::string_view(m.first) < k; });
}

}  // namespace

ParamValue::ParamValue(std::initializer_list<ParamValue> list) {
  const bool pairs = std::all_of(list.begin(), list.end(), [](const ParamValue& e) {
    return e.is_array() && e.size() == 2 && e[0].is_string();
  });
  if (pairs && list.size() > 0) {
    kind_ = Kind::Object;
    for (const ParamValue& e : list) (*this)[e[0].as_string()] = e[1];
  } else {
    kind_ = Kind::Array;
    array_.assign(list.begin(), list.end());
  }
}

ParamValue ParamValue::array(std::initializer_list<ParamValue> elements) {
  return ParamValue(Array(elements.begin(), elements.end()));
}

ParamValue ParamValue::object() {
  ParamValue v;
  v.kind_ = Kind::Object;
  return v;
}

ParamValue ParamValue::parse(std::string_view text) {
  try {
    return to_param_value(nlohmann::json::parse(text));
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    auto pos = what.find("] ");
    throw std::invalid_argument(pos == std::string::npos ? what : what.substr(pos + 2));
  }
}

const char* ParamValue::kind_name() const {
  switch (kind_) {
    case Kind::Null:
      return "null";
    case Kind::Bool:
      return "boolean";
    case Kind::Integer:
    case Kind::Unsigned:
    case Kind::Float:
      return "number";
    case Kind::String:
      return "string";
    case Kind::Array:
      return "array";
    case Kind::Object:
      return "object";
  }
  return "?";
}

bool ParamValue::as_bool() const {
  if (kind_ != Kind::Bool) wrong_kind(*this, "boolean");
  return bool_;
}

int64_t ParamValue::as_int() const {
  switch (kind_) {
    case Kind::Integer:
      return int_;
    case Kind::Unsigned:
      return int64_t(uint_);
    case Kind::Float:
      return int64_t(float_);
    default:
      wrong_kind(*this, "number");
  }
}

uint64_t ParamValue::as_unsigned() const {
  switch (kind_) {
    case Kind::Integer:
      return uint64_t(int_);
    case Kind::Unsigned:
      return uint_;
    case Kind::Float:
      return uint64_t(float_);
    default:
      wrong_kind(*this, "number");
  }
}

double ParamValue::as_double() const {
  switch (kind_) {
    case Kind::Integer:
      return double(int_);
    case Kind::Unsigned:
      return double(uint_);
    case Kind::Float:
      return float_;
    default:
      wrong_kind(*this, "number");
  }
}

const std::string& ParamValue::as_string() const {
  if (kind_ != Kind::String) wrong_kind(*this, "string");
  return string_;
}

const ParamValue::Array& ParamValue::elements() const { return kind_ == Kind::Array ? array_ : kNoElements; }

const ParamValue::Object& ParamValue::items() const { return kind_ == Kind::Object ? object_ : kNoMembers; }

const ParamValue* ParamValue::begin() const { return is_array() ? array_.data() : this; }

size_t ParamValue::size() const {
  switch (kind_) {
    case Kind::Null:
      return 0;
    case Kind::Array:
      return array_.size();
    case Kind::Object:
      return object_.size();
    default:
      return 1;
  }
}

const ParamValue& ParamValue::element(size_t index) const {
  if (kind_ != Kind::Array) wrong_kind(*this, "array");
  if (index >= array_.size())
    throw std::out_of_range("index " + std::to_string(index) + " is past the end of an array of " +
                            std::to_string(array_.size()));
  return array_[index];
}

const ParamValue* ParamValue::find(std::string_view key) const {
  if (kind_ != Kind::Object) return nullptr;
  auto it = lower_bound_of(object_, key);
  return it != object_.end() && std::string_view(it->first) == key ? &it->second : nullptr;
}

const ParamValue& ParamValue::at(std::string_view key) const {
  if (kind_ != Kind::Object) wrong_kind(*this, "object");
  if (const ParamValue* v = find(key)) return *v;
  throw std::out_of_range("key '" + std::string(key) + "' not found");
}

const ParamValue& ParamValue::operator[](std::string_view key) const {
  const ParamValue* v = find(key);
  return v ? *v : kNull;
}

ParamValue& ParamValue::operator[](std::string_view key) {
  if (kind_ == Kind::Null) kind_ = Kind::Object;
  if (kind_ != Kind::Object) wrong_kind(*this, "object");
  auto it = lower_bound_of(object_, key);
  if (it == object_.end() || it->first != key)
    it = object_.insert(it, Member(std::string(key), ParamValue()));
  return it->second;
}

bool ParamValue::erase(std::string_view key) {
  if (kind_ != Kind::Object) return false;
  auto it = lower_bound_of(object_, key);
  if (it == object_.end() || it->first != key) return false;
  object_.erase(it);
  return true;
}

void ParamValue::push_back(ParamValue element) {
  if (kind_ == Kind::Null) kind_ = Kind::Array;
  if (kind_ != Kind::Array) wrong_kind(*this, "array");
  array_.push_back(std::move(element));
}

std::string ParamValue::dump(int indent) const { return to_json(*this).dump(indent); }

bool ParamValue::equal(const ParamValue& a, const ParamValue& b) {
  if (a.is_number() && b.is_number()) return to_json(a) == to_json(b);  // nlohmann's mixed-kind rules
  if (a.kind_ != b.kind_) return false;
  switch (a.kind_) {
    case Kind::Null:
      return true;
    case Kind::Bool:
      return a.bool_ == b.bool_;
    case Kind::String:
      return a.string_ == b.string_;
    case Kind::Array:
      return a.array_ == b.array_;
    case Kind::Object:
      return a.object_ == b.object_;
    default:
      return false;
  }
}

nlohmann::json to_json(const ParamValue& v) {
  switch (v.kind()) {
    case ParamValue::Kind::Null:
      return nullptr;
    case ParamValue::Kind::Bool:
      return v.as_bool();
    case ParamValue::Kind::Integer:
      return v.as_int();
    case ParamValue::Kind::Unsigned:
      return v.as_unsigned();
    case ParamValue::Kind::Float:
      return v.as_double();
    case ParamValue::Kind::String:
      return v.as_string();
    case ParamValue::Kind::Array: {
      nlohmann::json a = nlohmann::json::array();
      for (const ParamValue& e : v.elements()) a.push_back(to_json(e));
      return a;
    }
    case ParamValue::Kind::Object: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& [k, e] : v.items()) o[k] = to_json(e);
      return o;
    }
  }
  return nullptr;
}

ParamValue to_param_value(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return nullptr;
    case nlohmann::json::value_t::boolean:
      return j.get<bool>();
    case nlohmann::json::value_t::number_integer:
      return j.get<int64_t>();
    case nlohmann::json::value_t::number_unsigned:
      return j.get<uint64_t>();
    case nlohmann::json::value_t::number_float:
      return j.get<double>();
    case nlohmann::json::value_t::string:
      return j.get_ref<const std::string&>();
    case nlohmann::json::value_t::array: {
      ParamValue::Array a;
      a.reserve(j.size());
      for (const auto& e : j) a.push_back(to_param_value(e));
      return ParamValue(std::move(a));
    }
    case nlohmann::json::value_t::object: {
      ParamValue o = ParamValue::object();
      for (const auto& [k, e] : j.items()) o[k] = to_param_value(e);
      return o;
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  throw std::invalid_argument("binary JSON values are not param values");
}

std::ostream& operator<<(std::ostream& os, const ParamValue& value) { return os << value.dump(); }

ParamValue json_document(const Value& value) {
  if (auto* j = dynamic_cast<const JsonValue*>(&value)) return to_param_value(j->doc);
  return nullptr;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
