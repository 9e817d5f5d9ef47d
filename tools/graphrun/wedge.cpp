#include "wedge.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "image/oiio_module.h"
#include "texgraph/atomic_file.h"

namespace graphrun {

std::vector<std::string> split_wedge_values(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < list.size(); ++i) {
    char c = list[i];
    if (in_string) {
      if (c == '\\' && i + 1 < list.size())
        cur += c, c = list[++i];
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

namespace {
struct Axis {
  std::string name;
  std::vector<std::string> values;
};

// DejaVu (Debian's fonts-dejavu-core, installed by tools/install-deps.sh) if present, else OIIO's default.
std::string label_font() {
  const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  return std::filesystem::exists(path) ? path : "";
}

std::string safe_label(std::string s) {
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return s;
}
}  // namespace

int run_wedges(const texgraph::Graph& graph, const std::vector<std::string>& wedges,
               const std::string& out_dir, bool allow_outside, texgraph::Evaluator& evaluator,
               const texgraph::EvalOptions& options, const std::string& sheet_image, bool quiet) {
  std::vector<Axis> axes;
  std::vector<texgraph::Diagnostic> problems;
  for (auto& w : wedges) {
    auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0) {
      problems.push_back({"--wedge", "", "", "", fmt::format("'{}' is not NAME=V1,V2,...", w)});
      continue;
    }
    axes.push_back({w.substr(0, eq), split_wedge_values(w.substr(eq + 1))});
  }
  // Validate every variant before computing any of them.
  size_t count = 1;
  for (auto& a : axes) count *= a.values.size();
  std::vector<std::pair<std::string, texgraph::ResolvedGraph>> variants;
  for (size_t k = 0; k < count && problems.empty(); ++k) {
    texgraph::Graph g = graph;
    std::string label, dir;
    size_t rest = k;
    for (auto& a : axes) {
      const std::string& v = a.values[rest % a.values.size()];
      rest /= a.values.size();
      label += (label.empty() ? "" : " ") + a.name + "=" + v;
      dir += (dir.empty() ? "" : "__") + safe_label(a.name + "=" + v);
      try {
        g.set(a.name, texgraph::Graph::parse_set_value(v), "--set");
      } catch (const texgraph::GraphError& e) {
        problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
    if (!problems.empty()) break;
    try {
      variants.emplace_back(label, g.resolve(std::filesystem::path(out_dir) / dir, allow_outside));
    } catch (const texgraph::GraphError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw texgraph::GraphError(problems);

  // Variants share the evaluator, so everything upstream of the wedged params is computed once.
  const int cell = 256, label_h = 20;
  const int cols = int(axes[0].values.size()), rows = int(count) / cols;
  texgraph::imaging::oiio::ContactSheet sheet;
  sheet.width = cols * cell;
  sheet.height = rows * (cell + label_h);
  sheet.cell = cell;
  sheet.label_height = label_h;
  sheet.font = label_font();
  for (size_t k = 0; k < variants.size(); ++k) {
    auto& [label, resolved] = variants[k];
    auto r = evaluator.evaluate(resolved, options);
    for (auto& w : r.warnings)
      std::fprintf(stderr, "warning: wedge %s: %s (%s): %s\n", label.c_str(), w.node.c_str(), w.type.c_str(),
                   w.message.c_str());
    if (!quiet)
      std::fprintf(stderr, "graphrun: wedge %zu/%zu %s: %zu nodes computed in %.2f s\n", k + 1,
                   variants.size(), label.c_str(), r.computed_count(), r.total_seconds);
    sheet.cells.push_back({(resolved.out_dir / sheet_image).string(), label, int(k % size_t(cols)) * cell,
                           int(k / size_t(cols)) * (cell + label_h)});
  }
  auto sheet_path = std::filesystem::path(out_dir) / "contact_sheet.png";
  std::filesystem::create_directories(sheet_path.parent_path());
  texgraph::AtomicFile file(sheet_path);
  try {
    // The labels need a font renderer: OpenImageIO's, loaded for the sheet.
    texgraph::imaging::oiio_module("the contact sheet").contact_sheet(sheet, file.temp_path());
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "graphrun: error: cannot write %s: %s\n", sheet_path.string().c_str(), e.what());
    return 3;
  }
  file.commit();
  if (!quiet) std::fprintf(stderr, "graphrun: contact sheet %s\n", sheet_path.string().c_str());
  return 0;
}

}  // namespace graphrun
