#include "scene/name_match.h"

#include <algorithm>

#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

std::string_view strip_namespace(std::string_view name) {
  const size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

namespace {

// Matches a [...] class at p (p points at '['); advances p past it. Returns false (and leaves
// `ok` false) for an unterminated class, which is then taken literally.
bool match_class(std::string_view pat, size_t& p, char c, bool& ok) {
  size_t i = p + 1;
  bool negate = false;
  if (i < pat.size() && (pat[i] == '!' || pat[i] == '^')) negate = true, ++i;
  bool hit = false;
  bool first = true;
  for (; i < pat.size() && (pat[i] != ']' || first); ++i, first = false) {
    if (i + 2 < pat.size() && pat[i + 1] == '-' && pat[i + 2] != ']') {
      if (c >= pat[i] && c <= pat[i + 2]) hit = true;
      i += 2;
    } else if (pat[i] == c) {
      hit = true;
    }
  }
  if (i >= pat.size()) {
    ok = false;
    return false;
  }
  ok = true;
  p = i + 1;
  return hit != negate;
}

}  // namespace

bool glob_match(std::string_view pat, std::string_view text) {
  // Iterative matcher with one backtrack point for the last '*' (linear for ordinary patterns).
  size_t p = 0, t = 0, star_p = std::string_view::npos, star_t = 0;
  while (t < text.size()) {
    if (p < pat.size() && pat[p] == '*') {
      star_p = p++;
      star_t = t;
      continue;
    }
    if (p < pat.size()) {
      if (pat[p] == '?') {
        ++p, ++t;
        continue;
      }
      if (pat[p] == '[') {
        size_t q = p;
        bool ok = false;
        bool hit = match_class(pat, q, text[t], ok);
        if (ok && hit) {
          p = q, ++t;
          continue;
        }
        if (!ok && text[t] == '[') {  // unterminated: a literal '['
          ++p, ++t;
          continue;
        }
      } else if (pat[p] == text[t]) {
        ++p, ++t;
        continue;
      }
    }
    if (star_p == std::string_view::npos) return false;
    p = star_p + 1;
    t = ++star_t;
  }
  while (p < pat.size() && pat[p] == '*') ++p;
  return p == pat.size();
}

bool name_matches(std::string_view pattern, std::string_view name) {
  return glob_match(pattern, name) || glob_match(strip_namespace(pattern), strip_namespace(name));
}

std::vector<uint32_t> match_objects(const Scene& scene, const std::vector<std::string>& patterns,
                                    SceneInput input) {
  if (patterns.empty()) throw SceneError(input, "no object names given");
  std::vector<uint32_t> out;
  for (const auto& pattern : patterns) {
    if (pattern.empty()) throw SceneError(input, "empty object name");
    bool any = false;
    for (uint32_t i = 0; i < scene.nodes.size(); ++i) {
      const SceneNode& n = scene.nodes[i];
      if (n.meshes.empty() || !name_matches(pattern, n.name)) continue;
      any = true;
      if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    }
    if (any) continue;
    std::string msg = "no object matches '" + pattern + "' (namespaces ignored)";
    for (const auto& n : scene.nodes)
      if (n.meshes.empty() && name_matches(pattern, n.name)) {
        msg += "; node '" + n.name + "' has no geometry";
        break;
      }
    const auto names = scene.object_names();
    msg += "; the scene's objects are: ";
    const size_t shown = std::min<size_t>(names.size(), 40);
    for (size_t k = 0; k < shown; ++k) msg += (k ? ", " : "") + names[k];
    if (names.size() > shown) msg += ", ... (" + std::to_string(names.size()) + " in all)";
    if (names.empty()) msg += "(none)";
    throw SceneError(input, msg);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
