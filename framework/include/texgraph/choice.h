#pragma once
// A named set of values: an Enum param's choices and the C++ values they stand for, declared once next
// to the enum and read by the param's spec, by compute and by anything else that parses the names:
//   inline constexpr Choice<Edge> kEdges[] = {{"clamp", Edge::Clamp}, {"zero", Edge::Zero}};
//   .choices = choice_names(kEdges)    // in the ParamSpec
//   p.get_enum("edge", kEdges)         // in compute (texgraph/node.h)
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

template <class E>
struct Choice {
  std::string_view name;
  E value;
};

template <class E, size_t N>
std::vector<std::string> choice_names(const Choice<E> (&choices)[N]) {
  std::vector<std::string> names;
  for (const Choice<E>& c : choices) names.emplace_back(c.name);
  return names;
}

// The value named `name`, or nullptr.
template <class E, size_t N>
const E* find_choice(const Choice<E> (&choices)[N], std::string_view name) {
  for (const Choice<E>& c : choices)
    if (c.name == name) return &c.value;
  return nullptr;
}

// The name of `value` ("" if the table lacks it).
template <class E, size_t N>
std::string_view choice_name(const Choice<E> (&choices)[N], E value) {
  for (const Choice<E>& c : choices)
    if (c.value == value) return c.name;
  return {};
}

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
