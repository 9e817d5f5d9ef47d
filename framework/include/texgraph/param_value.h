#pragma once
// A param value: what a graph file writes for a node param or a graph parameter (null, a bool, a number, a
// string, an array, an object). It stands in the public headers where a JSON library would otherwise be
// needed, so that hosts do not compile one; texgraph/json.h converts to and from nlohmann::json for hosts
// that use it. Literals convert implicitly, as in node specs and builder calls:
//   .default_value = 2.0                      .default_value = ParamValue::array({1024, 1024})
//   b.add("filter.gaussian", {{"sigma", 2}})  // a list of {"key", value} pairs is an object
// An object's keys are kept sorted; dump() writes the same text as nlohmann::json::dump.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

class Value;

class ParamValue {
 public:
  enum class Kind { Null, Bool, Integer, Unsigned, Float, String, Array, Object };
  using Array = std::vector<ParamValue>;
  using Member = std::pair<std::string, ParamValue>;
  using Object = std::vector<Member>;  // sorted by key, keys unique

  ParamValue() = default;
  ParamValue(std::nullptr_t) {}  // NOLINT(google-explicit-constructor): literals convert implicitly
  ParamValue(bool b) : kind_(Kind::Bool), bool_(b) {}  // NOLINT(google-explicit-constructor)
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  ParamValue(T v)  // NOLINT(google-explicit-constructor)
      : kind_(std::is_signed_v<T> ? Kind::Integer : Kind::Unsigned) {
    if constexpr (std::is_signed_v<T>)
      int_ = int64_t(v);
    else
      uint_ = uint64_t(v);
  }
  template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
  ParamValue(T v) : kind_(Kind::Float), float_(double(v)) {}      // NOLINT(google-explicit-constructor)
  ParamValue(const char* s) : kind_(Kind::String), string_(s) {}  // NOLINT(google-explicit-constructor)
  ParamValue(std::string s) : kind_(Kind::String), string_(std::move(s)) {}  // NOLINT
  ParamValue(std::string_view s) : kind_(Kind::String), string_(s) {}        // NOLINT
  ParamValue(Array a) : kind_(Kind::Array), array_(std::move(a)) {}          // NOLINT
  template <class T,
            std::enable_if_t<std::is_constructible_v<ParamValue, const T&> && !std::is_same_v<T, ParamValue>,
                             int> = 0>
  ParamValue(const std::vector<T>& v) : kind_(Kind::Array), array_(v.begin(), v.end()) {}  // NOLINT
  // As nlohmann::json reads a braced list: an object when every element is a [string, value] pair, else
  // an array.
  ParamValue(std::initializer_list<ParamValue> list);  // NOLINT(google-explicit-constructor)

  static ParamValue array(std::initializer_list<ParamValue> elements = {});
  static ParamValue object();  // empty; add members with operator[]
  // JSON text -> value; throws std::invalid_argument naming the line and column of a syntax error.
  static ParamValue parse(std::string_view text);

  Kind kind() const { return kind_; }
  // The name of the kind for messages: "null", "boolean", "number", "string", "array", "object".
  const char* kind_name() const;
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_boolean() const { return kind_ == Kind::Bool; }
  bool is_number() const { return kind_ == Kind::Integer || kind_ == Kind::Unsigned || kind_ == Kind::Float; }
  bool is_number_integer() const { return kind_ == Kind::Integer || kind_ == Kind::Unsigned; }
  bool is_number_unsigned() const { return kind_ == Kind::Unsigned; }
  bool is_number_float() const { return kind_ == Kind::Float; }
  bool is_string() const { return kind_ == Kind::String; }
  bool is_array() const { return kind_ == Kind::Array; }
  bool is_object() const { return kind_ == Kind::Object; }

  // bool, any arithmetic type (numbers convert between each other, as in nlohmann::json) or std::string;
  // throws std::invalid_argument for another kind.
  template <class T>
  T get() const {
    if constexpr (std::is_same_v<T, bool>) {
      return as_bool();
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      return T(as_int());
    } else if constexpr (std::is_integral_v<T>) {
      return T(as_unsigned());
    } else if constexpr (std::is_floating_point_v<T>) {
      return T(as_double());
    } else {
      static_assert(std::is_same_v<T, std::string>, "ParamValue::get: bool, a number type or std::string");
      return as_string();
    }
  }
  bool as_bool() const;
  int64_t as_int() const;
  uint64_t as_unsigned() const;
  double as_double() const;
  const std::string& as_string() const;

  // Elements of an array, members of an object (empty for other kinds).
  const Array& elements() const;
  const Object& items() const;
  // Range-for over an array's elements; a bool, number or string is a range of itself alone (as in
  // nlohmann::json); null and objects are empty ranges (iterate an object's items()).
  const ParamValue* begin() const;
  const ParamValue* end() const { return begin() + (is_array() ? array_.size() : is_object() ? 0 : size()); }
  // Elements or members; 0 for null, 1 for a bool, number or string (as nlohmann::json counts).
  size_t size() const;
  bool empty() const { return size() == 0; }

  // Array element; at() throws std::out_of_range past the end or for another kind. Templates, so that a
  // literal 0 is an index rather than a null key.
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  const ParamValue& at(I index) const {
    return element(size_t(index));
  }
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  const ParamValue& operator[](I index) const {
    return element(size_t(index));
  }
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  ParamValue& operator[](I index) {
    return const_cast<ParamValue&>(element(size_t(index)));
  }
  // Object member; at() throws std::out_of_range for a missing key, operator[] returns null for it.
  const ParamValue& at(std::string_view key) const;
  const ParamValue& operator[](std::string_view key) const;
  const ParamValue& operator[](const char* key) const { return (*this)[std::string_view(key)]; }
  const ParamValue* find(std::string_view key) const;  // nullptr if missing or not an object
  bool contains(std::string_view key) const { return find(key) != nullptr; }
  // Member for writing: null becomes an empty object, a missing key is added as null.
  ParamValue& operator[](std::string_view key);
  ParamValue& operator[](const char* key) { return (*this)[std::string_view(key)]; }
  bool erase(std::string_view key);  // true if it was there
  // Appends to an array; null becomes an empty array first.
  void push_back(ParamValue element);

  // JSON text: compact for indent < 0, else pretty with that many spaces (nlohmann::json::dump's output).
  std::string dump(int indent = -1) const;

  // Numbers compare by value whatever their kind (1 == 1.0), as in nlohmann::json.
  friend bool operator==(const ParamValue& a, const ParamValue& b) { return equal(a, b); }
  friend bool operator!=(const ParamValue& a, const ParamValue& b) { return !equal(a, b); }

 private:
  const ParamValue& element(size_t index) const;
  static bool equal(const ParamValue& a, const ParamValue& b);
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  int64_t int_ = 0;
  uint64_t uint_ = 0;
  double float_ = 0;
  std::string string_;
  Array array_;
  Object object_;
};

// Writes dump()'s text, so that test frameworks and logs print a value as JSON (not as a range of itself).
TEXGRAPH_API std::ostream& operator<<(std::ostream& os, const ParamValue& value);

// The document of a "json" value (JsonValue, texgraph/json_value.h: what scene.info and report.hotspots
// give) as a ParamValue; null for a value of another type.
ParamValue json_document(const Value& value);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
