// One param value against its ParamSpec: type, range, choices.
#include <fmt/format.h>

#include <cmath>

#include "resolve_steps.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

std::string kind_of(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

}  // namespace

std::string short_dump(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string check_param(const ParamSpec& p, json& v) {
  auto in_range = [&](double x) -> std::string {
    if (!std::isfinite(x)) return fmt::format("must be finite, got {}", x);
    if (p.min && x < *p.min) return fmt::format("{} is below the minimum {}", x, *p.min);
    if (p.max && x > *p.max) return fmt::format("{} is above the maximum {}", x, *p.max);
    return "";
  };
  auto as_int = [&](json& e) -> bool {
    if (e.is_number_integer()) return true;
    if (e.is_number_float()) {
      double d = e.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) {
        e = int64_t(d);
        return true;
      }
    }
    return false;
  };
  switch (p.type) {
    case ParamType::Bool:
      return v.is_boolean() ? ""
                            : fmt::format("expected true or false, got {} {}", kind_of(v), short_dump(v));
    case ParamType::Int:
      if (!as_int(v)) return fmt::format("expected an integer, got {} {}", kind_of(v), short_dump(v));
      return in_range(double(v.get<int64_t>()));
    case ParamType::Float:
      if (!v.is_number()) return fmt::format("expected a number, got {} {}", kind_of(v), short_dump(v));
      return in_range(v.get<double>());
    case ParamType::String:
      return v.is_string() ? "" : fmt::format("expected a string, got {} {}", kind_of(v), short_dump(v));
    case ParamType::Enum:
      if (!v.is_string() ||
          std::find(p.choices.begin(), p.choices.end(), v.get<std::string>()) == p.choices.end()) {
        std::string hint = v.is_string() ? did_you_mean(v.get<std::string>(), p.choices) : "";
        return fmt::format("expected one of {}, got {}{}", fmt::join(p.choices, ", "), short_dump(v),
                           hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint));
      }
      return "";
    case ParamType::InputPath:
    case ParamType::OutputPath:
      if (!v.is_string() || v.get<std::string>().empty())
        return fmt::format("expected a file path, got {} {}", kind_of(v), short_dump(v));
      if (v.get<std::string>().find('\0') != std::string::npos) return "a path cannot contain NUL";
      return "";
    case ParamType::IntPair:
      if (!v.is_array() || v.size() != 2)
        return fmt::format("expected [a, b] (two integers), got {}", short_dump(v));
      for (auto& e : v) {
        if (!as_int(e)) return fmt::format("expected [a, b] (two integers), got {}", short_dump(v));
        if (auto r = in_range(double(e.get<int64_t>())); !r.empty()) return r;
      }
      return "";
    case ParamType::FloatList:
      if (!v.is_array()) return fmt::format("expected a list of numbers, got {}", short_dump(v));
      if (p.size && v.size() != p.size) return fmt::format("expected {} numbers, got {}", p.size, v.size());
      for (auto& e : v) {
        if (!e.is_number()) return fmt::format("expected a list of numbers, got {}", short_dump(v));
        if (auto r = in_range(e.get<double>()); !r.empty()) return r;
      }
      return "";
    case ParamType::StringList:
      if (v.is_string()) return "";
      if (v.is_array() && !v.empty()) {
        for (auto& e : v)
          if (!e.is_string())
            return fmt::format("expected a string or a list of strings, got {}", short_dump(v));
        return "";
      }
      return fmt::format("expected a string or a non-empty list of strings, got {}", short_dump(v));
    case ParamType::Json:
      return "";
  }
  return "";
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
