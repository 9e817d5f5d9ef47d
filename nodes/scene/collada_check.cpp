#include "scene/collada_check.h"

#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>

#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

constexpr size_t npos = std::string_view::npos;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_uint_char(char c) { return (c >= '0' && c <= '9') || is_space(c); }
bool is_name_char(char c) { return !is_space(c) && c != '>' && c != '/' && c != '='; }

struct StartTag {
  std::string_view name;        // element name
  std::string_view attributes;  // text between the name and '>'
  size_t content = npos;        // just after '>', or npos for an empty element (<x/>)
};

// The start tag at `at` (which points at '<'), or nothing for end tags, comments and declarations.
std::optional<StartTag> start_tag(std::string_view text, size_t at) {
  size_t i = at + 1;
  if (i >= text.size() || !is_name_char(text[i]) || text[i] == '!' || text[i] == '?') return std::nullopt;
  while (i < text.size() && is_name_char(text[i])) ++i;
  const size_t close = text.find('>', i);
  if (close == npos) return std::nullopt;
  StartTag t{text.substr(at + 1, i - at - 1), text.substr(i, close - i), npos};
  if (text[close - 1] != '/') t.content = close + 1;
  return t;
}

// Value of attribute `name` (quoted with ' or "), if present.
std::optional<std::string_view> attribute(std::string_view attrs, std::string_view name) {
  for (size_t at = attrs.find(name); at != npos; at = attrs.find(name, at + 1)) {
    if (at > 0 && !is_space(attrs[at - 1])) continue;
    size_t i = at + name.size();
    while (i < attrs.size() && is_space(attrs[i])) ++i;
    if (i >= attrs.size() || attrs[i] != '=') continue;
    ++i;
    while (i < attrs.size() && is_space(attrs[i])) ++i;
    if (i >= attrs.size() || (attrs[i] != '"' && attrs[i] != '\'')) continue;
    const size_t end = attrs.find(attrs[i], i + 1);
    if (end == npos) return std::nullopt;
    return attrs.substr(i + 1, end - i - 1);
  }
  return std::nullopt;
}

// A non-negative integer attribute; `fallback` when absent. Refuses anything else.
uint64_t count_attribute(std::string_view attrs, std::string_view name, uint64_t fallback,
                         const std::string& where, const std::filesystem::path& file) {
  const auto v = attribute(attrs, name);
  if (!v) return fallback;
  if (v->empty() || v->size() > 15 || v->find_first_not_of("0123456789") != npos)
    throw SceneError(SceneInput::Source, "'" + file.filename().string() + "': " + where + " has " +
                                             std::string(name) + "=\"" + std::string(*v) +
                                             "\" (a non-negative integer is required)");
  return std::strtoull(std::string(*v).c_str(), nullptr, 10);
}

uint64_t token_count(std::string_view s) {
  uint64_t n = 0;
  bool in = false;
  for (char c : s) {
    if (is_space(c))
      in = false;
    else if (!in)
      in = true, ++n;
  }
  return n;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw SceneError(SceneInput::Source, "'" + file.filename().string() + "': " + what);
}

}  // namespace

void check_collada_layout(std::string_view text, const std::filesystem::path& file) {
  static constexpr std::array<std::string_view, 4> kIndexLists = {"p", "v", "vcount", "h"};
  std::map<std::string, uint64_t, std::less<>> array_sizes;  // by id
  struct Accessor {
    std::string source;
    uint64_t offset, count, stride;
  };
  std::vector<Accessor> accessors;
  for (size_t at = text.find('<'); at != npos; at = text.find('<', at + 1)) {
    const auto tag = start_tag(text, at);
    if (!tag) continue;
    const std::string name(tag->name);
    const size_t end = tag->content == npos ? npos : text.find('<', tag->content);
    const std::string_view content =
        tag->content == npos ? std::string_view()
                             : text.substr(tag->content, (end == npos ? text.size() : end) - tag->content);
    bool index_list = false;
    for (std::string_view l : kIndexLists) index_list |= tag->name == l;
    if (index_list) {
      for (size_t i = 0; i < content.size(); ++i)
        if (!is_uint_char(content[i]))
          fail(file, "<" + name + "> holds a character that is not part of an unsigned integer at byte " +
                         std::to_string(tag->content + i) +
                         " (Collada index lists are whitespace-separated unsigned integers)");
    } else if (name.size() > 6 && name.compare(name.size() - 6, 6, "_array") == 0) {
      const std::string where = "<" + name + ">";
      const uint64_t count = count_attribute(tag->attributes, "count", 0, where, file);
      const uint64_t values = token_count(content);
      if (values != count)
        fail(file, where + " says count=\"" + std::to_string(count) + "\" but holds " +
                       std::to_string(values) + " values");
      if (const auto id = attribute(tag->attributes, "id")) array_sizes[std::string(*id)] = count;
    } else if (name == "accessor") {
      const std::string where = "<accessor>";
      const auto source = attribute(tag->attributes, "source");
      accessors.push_back({source ? std::string(*source) : std::string(),
                           count_attribute(tag->attributes, "offset", 0, where, file),
                           count_attribute(tag->attributes, "count", 0, where, file),
                           count_attribute(tag->attributes, "stride", 1, where, file)});
    }
    if (end != npos && end > at) at = end - 1;  // resume at the next tag after this element's text
  }
  for (const Accessor& a : accessors) {
    const std::string id = !a.source.empty() && a.source[0] == '#' ? a.source.substr(1) : a.source;
    const auto it = array_sizes.find(id);
    if (it == array_sizes.end()) continue;  // an array elsewhere: Assimp reports unresolved references
    // In double: 15-digit attributes could overflow 64 bits; sizes that matter are far below 2^53.
    if (a.count > 0 && double(a.offset) + double(a.count) * double(a.stride) > double(it->second))
      fail(file, "<accessor source=\"" + a.source + "\"> reads " +
                     std::to_string(double(a.offset) + double(a.count) * double(a.stride)) +
                     " values (offset + count x stride) from an array of " + std::to_string(it->second));
  }
}

void check_collada_layout(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  check_collada_layout(text, file);
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
