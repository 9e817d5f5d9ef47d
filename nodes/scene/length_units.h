#pragma once
// Lengths in params: a bare number is in scene units; a string carries a unit ("2mm", "0.5 cm",
// "1.5 m", "0.1in"; "1.5" alone is scene units). Converting a unit needs the scene's declared unit
// (Scene::metres_per_unit); a scene that declares none accepts bare numbers only.
#include <string>

#include "texgraph/node.h"

namespace texgraph::scene {

struct Length {
  double value = 0;   // in `unit`
  double metres = 0;  // metres per `unit`; 0 when the length is in scene units
  std::string unit;   // "mm", "cm", ..., or "" for scene units
  bool in_scene_units() const { return metres == 0; }
};

// Throws NodeError(param, ...) for anything but a finite non-negative number or such a string.
Length parse_length(const json& value, const std::string& param);
// The length in scene units. Throws NodeError(param, ...) when it has a unit and the scene declares none.
double to_scene_units(const Length& length, double metres_per_unit, const std::string& param);
// Metres per `unit` ("mm" -> 0.001), 0 for a name that is not a unit.
double unit_in_metres(const std::string& unit);
// "0.002 (2 mm)" style text for messages: scene units, and metres when the unit is known.
std::string describe_length(double scene_units, double metres_per_unit);

}  // namespace texgraph::scene
