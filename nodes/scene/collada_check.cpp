#include "scene/collada_check.h"

#include <array>
#include <fstream>
#include <iterator>
#include <string>

#include "texgraph/node.h"

namespace texgraph::scene {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_uint_char(char c) { return (c >= '0' && c <= '9') || is_space(c); }

// Position just after the start tag "<name>" or "<name ...>" found at `at` (which points at '<'), or npos
// when the tag there is another element ("<param" is not "<p").
size_t after_start_tag(std::string_view text, size_t at, std::string_view name) {
  const size_t end_of_name = at + 1 + name.size();
  if (text.compare(at + 1, name.size(), name) != 0 || end_of_name >= text.size())
    return std::string_view::npos;
  const char next = text[end_of_name];
  if (next != '>' && !is_space(next)) return std::string_view::npos;
  const size_t close = text.find('>', end_of_name);
  if (close == std::string_view::npos || text[close - 1] == '/') return std::string_view::npos;  // <p/>
  return close + 1;
}

}  // namespace

void check_collada_index_lists(std::string_view text, const std::filesystem::path& file) {
  static constexpr std::array<std::string_view, 4> kLists = {"p", "v", "vcount", "h"};
  for (size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    for (std::string_view name : kLists) {
      const size_t begin = after_start_tag(text, at, name);
      if (begin == std::string_view::npos) continue;
      const size_t end = text.find('<', begin);
      const size_t stop = end == std::string_view::npos ? text.size() : end;
      for (size_t i = begin; i < stop; ++i)
        if (!is_uint_char(text[i]))
          throw NodeError("source",
                          "'" + file.filename().string() + "': <" + std::string(name) +
                              "> holds a character that is not part of an unsigned integer at byte " +
                              std::to_string(i) +
                              " (Collada index lists are whitespace-separated "
                              "unsigned integers)");
      at = stop - 1;  // resume at the list's end tag
      break;
    }
  }
}

void check_collada_index_lists(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  check_collada_index_lists(text, file);
}

}  // namespace texgraph::scene
