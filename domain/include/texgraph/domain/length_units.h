#pragma once
// Lengths in params (every family that takes a length reads them so): a bare number is in scene units; a
// string carries a unit ("2mm", "0.5 cm", "1.5 m", "0.1in"; "1.5" alone is scene units). Converting a unit
// needs the scene's declared unit (Scene::metres_per_unit); a scene that declares none accepts bare numbers
// only.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "texgraph/export.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct Length {
  double value = 0;   // in `unit`
  double metres = 0;  // metres per `unit`; 0 when the length is in scene units
  std::string unit;   // "mm", "cm", ..., or "" for scene units
  bool in_scene_units() const { return metres == 0; }
};

// parse_length: throws NodeError(param, ...) for anything but a finite non-negative number or such a
// string. unit_in_metres: metres per unit name ("mm" -> 0.001), 0 for a name that is not a unit.
// to_scene_units: throws NodeError(param, ...) when the length has a unit and the scene declares none.
// describe_length: "0.002 scene units (2 mm)" for messages.

namespace length_detail {

struct UnitName {
  const char* name;
  double metres;
};
constexpr UnitName kUnits[] = {{"um", 1e-6}, {"mm", 1e-3}, {"cm", 1e-2},   {"dm", 0.1},
                               {"m", 1.0},   {"km", 1e3},  {"in", 0.0254}, {"ft", 0.3048}};

inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace length_detail

inline Length parse_length(const ParamValue& value, const std::string& param) {
  Length out;
  if (value.is_number()) {
    out.value = value.get<double>();
  } else if (value.is_string()) {
    const std::string text = value.get<std::string>();
    const char* begin = text.c_str();
    char* end = nullptr;
    out.value = std::strtod(begin, &end);
    if (end == begin)
      throw NodeError(param,
                      "'" + text + "' is not a length (a number, or a number and a unit: 2mm, 0.5cm, 1.5m)");
    std::string unit(end);
    while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
    while (!unit.empty() && unit.back() == ' ') unit.pop_back();
    if (!unit.empty()) {
      bool known = false;
      for (const auto& u : length_detail::kUnits)
        if (unit == u.name) out.metres = u.metres, out.unit = u.name, known = true;
      if (!known)
        throw NodeError(
            param, "unknown unit '" + unit + "' in '" + text + "' (units: um, mm, cm, dm, m, km, in, ft)");
    }
  } else {
    throw NodeError(param, "expected a length: a number in scene units or a string such as \"2mm\"");
  }
  if (!std::isfinite(out.value) || out.value < 0) throw NodeError(param, "must be a finite length >= 0");
  return out;
}

inline double unit_in_metres(const std::string& unit) {
  for (const auto& u : length_detail::kUnits)
    if (unit == u.name) return u.metres;
  return 0;
}

inline double to_scene_units(const Length& length, double metres_per_unit, const std::string& param) {
  if (length.in_scene_units()) return length.value;
  if (!(metres_per_unit > 0))
    throw NodeError(param, "'" + length_detail::number_text(length.value) + length.unit +
                               "' has a unit, but the scene declares none (OBJ and built-in scenes): give "
                               "the length in scene units, or set scene.load's 'unit'");
  return length.value * length.metres / metres_per_unit;
}

inline std::string describe_length(double scene_units, double metres_per_unit) {
  std::string s = length_detail::number_text(scene_units) + " scene units";
  if (metres_per_unit > 0) {
    const double m = scene_units * metres_per_unit;
    s += " (" +
         (m < 0.01 ? length_detail::number_text(m * 1000) + " mm"
          : m < 1  ? length_detail::number_text(m * 100) + " cm"
                   : length_detail::number_text(m) + " m") +
         ")";
  }
  return s;
}

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
