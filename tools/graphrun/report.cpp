#include "report.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include "heat_legend.h"
#include "image/png_writer.h"
#include "texgraph/atomic_file.h"
#include "texgraph/domain/samples.h"
#include "thumbnail.h"

namespace graphrun {

const std::map<std::string, std::string>& embedded_files();  // report_page/*, embedded by CMake

namespace {

namespace fs = std::filesystem;
using texgraph::json;

constexpr int kThumbnailSide = 256;
constexpr int kModelTextureSide = 2048;
constexpr const char* kModelViewerFile = "model-viewer-umd.min.js";

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t v =
        uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
    out += digits[v >> 18], out += digits[(v >> 12) & 63], out += digits[(v >> 6) & 63],
        out += digits[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    out += digits[v >> 18], out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A script that sets a global: what a file:// page can load where it could not fetch() JSON.
std::string script_setting(const std::string& name, const json& value) {
  // "</" inside a string would end an inline script; in a separate file it is harmless, but escape anyway.
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string safe;
  safe.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += text[i];
    }
  }
  return "window." + name + " = " + safe + ";\n";
}

std::string file_name_for(const std::string& node, const std::string& port) {
  std::string s = node + "." + port;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return s;
}

std::string relative_to(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  auto rel = fs::relative(file, dir, ec);
  return ec || rel.empty() ? file.string() : rel.generic_string();
}

std::string encode_png(const texgraph::ImageBuffer& pixels, bool srgb, const fs::path& scratch_dir) {
  texgraph::AtomicFile tmp(scratch_dir / "encode.png");  // never committed: removed on scope exit
  texgraph::imaging::PngEncodeOptions o;
  o.srgb = srgb;
  o.level = 6;
  texgraph::imaging::write_png(pixels, tmp.temp_path(), o, 1);
  return read_file(tmp.temp_path());
}

json stats_json(const ImageStats& s) {
  json ch = json::array();
  for (auto& c : s.channel)
    ch.push_back({{"min", c.min},
                  {"max", c.max},
                  {"mean", c.mean},
                  {"nonzero", c.nonzero},
                  {"non_finite", c.non_finite}});
  return {{"width", s.width},
          {"height", s.height},
          {"channels", s.channels},
          {"tiles", s.tiles},
          {"role", s.color ? "color" : "data"},
          {"channel_stats", ch}};
}

// The image shown on the model when the page's toggle says "heat map": the value written as heatmap.*,
// else the first colormap node's.
texgraph::ValuePtr heat_map_value(const texgraph::ResolvedGraph& g, const texgraph::EvalResult& r) {
  auto image_of = [&](const texgraph::Source& s) -> texgraph::ValuePtr {
    auto v = r.value(s.node, s.port);
    return std::dynamic_pointer_cast<const texgraph::Image>(v) ? v : nullptr;
  };
  for (auto& id : g.topo_order) {
    auto& n = g.nodes.at(id);
    if (n.type->spec.type != "image.write" || !n.params.contains("path")) continue;
    if (fs::path(n.params["path"].get<std::string>()).stem() != "heatmap") continue;
    for (auto& [port, srcs] : n.inputs)
      if (!srcs.empty())
        if (auto v = image_of(srcs.front())) return v;
  }
  for (auto& id : g.topo_order)
    if (g.nodes.at(id).type->spec.type == "colormap")
      if (auto v = image_of({id, ""})) return v;
  return nullptr;
}

// Heat map over mid grey, so texels without contacts read as neutral on the model.
texgraph::ImageBuffer heat_texture(const texgraph::Image& heat) {
  const auto& src = heat.first();
  const int side = std::max(src.width, src.height);
  texgraph::ImageBuffer b = side > kModelTextureSide ? downsample(src, src.width * kModelTextureSide / side,
                                                                  src.height * kModelTextureSide / side)
                                                     : src;
  texgraph::ImageBuffer out(b.width, b.height, 3);
  const bool alpha = b.channels == 2 || b.channels == 4;
  const float grey = 0.2f;  // linear; about 0.48 in sRGB
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x) {
      const float a = alpha ? std::clamp(b.at(x, y, b.channels - 1), 0.f, 1.f) : 1.f;
      for (int c = 0; c < 3; ++c) {
        const float v = b.at(x, y, std::min(c, b.channels >= 3 ? 2 : 0));
        out.at(x, y, c) = std::clamp(v, 0.f, 1.f) * a + grey * (1 - a);
      }
    }
  return out;
}

json warnings_json(const texgraph::EvalResult& r) {
  json out = json::array();
  for (auto& w : r.warnings) out.push_back({{"node", w.node}, {"type", w.type}, {"message", w.message}});
  return out;
}

}  // namespace

std::vector<std::string> nodes_needed_by_outputs(const texgraph::ResolvedGraph& graph) {
  std::set<std::string> seen;
  std::vector<std::string> stack(graph.outputs.begin(), graph.outputs.end());
  while (!stack.empty()) {
    auto id = stack.back();
    stack.pop_back();
    if (!seen.insert(id).second) continue;
    for (auto& [_, srcs] : graph.nodes.at(id).inputs)
      for (auto& s : srcs) stack.push_back(s.node);
  }
  std::vector<std::string> out;
  for (auto& id : graph.topo_order)
    if (seen.count(id)) out.push_back(id);
  return out;
}

std::optional<fs::path> find_model_viewer() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("TEXGRAPH_MODEL_VIEWER_DIR"); env && *env) dirs.emplace_back(env);
  // <prefix>/share/texgraph/graphs is a shipped-graph folder; the report's files sit beside it.
  for (auto& g : texgraph::shipped_graph_dirs()) dirs.push_back(g.parent_path() / "report");
#ifdef TEXGRAPH_MODEL_VIEWER_BUILD_DIR
  dirs.emplace_back(TEXGRAPH_MODEL_VIEWER_BUILD_DIR);
#endif
  for (const char* root : {"/usr/local/lib/node_modules", "/usr/lib/node_modules"})
    dirs.push_back(fs::path(root) / "@google" / "model-viewer" / "dist");
  std::error_code ec;
  for (auto& d : dirs)
    if (fs::is_regular_file(d / kModelViewerFile, ec)) return d;
  return std::nullopt;
}

ReportWriter::ReportWriter(fs::path out_dir) : dir_(std::move(out_dir) / "report") {}

fs::path ReportWriter::write(const texgraph::Graph& graph, const texgraph::ResolvedGraph& resolved,
                             const texgraph::EvalResult& result, const RunInfo& info) {
  fs::create_directories(dir_ / "thumbs");
  ++generation_;
  const fs::path out = resolved.out_dir;

  json nodes = json::array();
  std::set<std::string> thumbs_now;
  size_t hits = 0;
  json contacts_table = json::array();
  std::vector<std::string> written;
  for (auto& st : result.nodes) {
    auto& rn = resolved.nodes.at(st.id);
    const auto& spec = rn.type->spec;
    json n;
    n["id"] = st.id;
    n["type"] = st.type;
    n["seconds"] = st.seconds;
    n["cache"] = st.computed ? "computed" : "hit";
    n["source"] = st.source;
    n["bytes"] = st.bytes;
    n["summary"] = st.summary;
    hits += !st.computed;
    auto inst = graph.nodes().find(st.id);
    std::string doc = inst != graph.nodes().end() ? inst->second.doc : "";
    n["doc"] = doc;
    n["type_doc"] = texgraph::first_sentence(spec.doc);
    n["params"] = rn.params;
    n["is_output"] =
        std::find(graph.outputs().begin(), graph.outputs().end(), st.id) != graph.outputs().end();
    json inputs = json::array();
    for (auto& [port, srcs] : rn.inputs)
      for (auto& s : srcs) inputs.push_back({{"port", port}, {"from", s.node}, {"from_port", s.port}});
    n["inputs"] = inputs;
    json outputs = json::array();
    auto values = result.values.find(st.id);
    for (auto& o : spec.outputs) {
      json port = {{"name", o.name}, {"type", o.type}};
      texgraph::ValuePtr v;
      if (values != result.values.end())
        if (auto it = values->second.find(o.name); it != values->second.end()) v = it->second;
      if (v) port["summary"] = v->summary();
      if (auto image = std::dynamic_pointer_cast<const texgraph::Image>(v); image && !image->tiles.empty()) {
        const std::string file = file_name_for(st.id, o.name) + ".png";
        thumbs_now.insert(file);
        auto& entry = thumbs_[file];
        if (entry.value != v.get() || !fs::exists(dir_ / "thumbs" / file)) {
          ImageStats stats = image_stats(*image);
          Thumbnail t = make_thumbnail(*image, stats, kThumbnailSide);
          texgraph::write_file_atomically(dir_ / "thumbs" / file, encode_png(t.pixels, t.srgb, dir_));
          entry.value = v.get();
          entry.keep = v;
          entry.meta = stats_json(stats);
          entry.meta["thumbnail"] = "thumbs/" + file;
          entry.meta["thumbnail_size"] = {t.pixels.width, t.pixels.height};
          entry.meta["shown_range"] = {t.lo, t.hi};
        }
        port["image"] = entry.meta;
      }
      if (auto c = std::dynamic_pointer_cast<const texgraph::Contacts>(v)) {
        std::map<uint32_t, size_t> per_pair;
        for (uint32_t p : c->pair) ++per_pair[p];
        std::shared_ptr<const texgraph::Samples> samples;
        for (auto& [in_port, srcs] : rn.inputs)
          for (auto& s : srcs)
            if (!samples)
              samples = std::dynamic_pointer_cast<const texgraph::Samples>(result.value(s.node, s.port));
        // Every pair the sampler made, also those without a single contact.
        if (samples)
          for (size_t p = 0; p < samples->pair_count(); ++p) per_pair.emplace(uint32_t(p), 0);
        json pairs = json::array();
        for (auto& [p, count] : per_pair) {
          json row = {{"node", st.id}, {"pair", p}, {"contacts", count}};
          if (samples && p < samples->pair_count()) {
            auto names = samples->pair(p);
            row["scratcher"] = names.scratcher, row["scratchee"] = names.scratchee;
          }
          pairs.push_back(row);
          contacts_table.push_back(row);
        }
        port["contacts"] = {{"total", c->size()}, {"threshold", c->threshold}, {"pairs", pairs}};
      }
      if (auto list = texgraph::written_files(v); !list.empty()) {
        json files = json::array();
        for (auto& file : list) {
          files.push_back({{"path", relative_to(file.path, out)}, {"bytes", file.size}});
          written.push_back(file.path);
        }
        port["files"] = files;
      }
      outputs.push_back(port);
    }
    n["outputs"] = outputs;
    nodes.push_back(n);
  }
  for (auto it = thumbs_.begin(); it != thumbs_.end();) {  // nodes gone from the graph
    if (thumbs_now.count(it->first)) {
      ++it;
      continue;
    }
    std::error_code ec;
    fs::remove(dir_ / "thumbs" / it->first, ec);
    it = thumbs_.erase(it);
  }

  // The 3D view: a .glb this run wrote (model.glb first), else a model.glb found in the output folder.
  std::optional<fs::path> model;
  bool model_from_run = false;
  for (auto& w : written)
    if (fs::path(w).extension() == ".glb" && (!model || fs::path(w).filename() == "model.glb")) model = w;
  if (model) {
    model_from_run = true;
  } else if (std::error_code ec; fs::is_regular_file(out / "model.glb", ec)) {
    model = out / "model.glb";
  }
  json model_json = nullptr;
  auto viewer = find_model_viewer();
  if (model) {
    const std::string glb = read_file(*model);
    texgraph::write_file_atomically(
        dir_ / "model.js", script_setting("TEXGRAPH_MODEL", "data:model/gltf-binary;base64," + base64(glb)));
    model_json = {
        {"file", relative_to(*model, out)}, {"bytes", glb.size()}, {"written_by_run", model_from_run}};
    auto heat = heat_map_value(resolved, result);
    if (heat && heat.get() != heat_value_) {
      auto png = encode_png(heat_texture(*std::static_pointer_cast<const texgraph::Image>(heat)), true, dir_);
      heat_script_ = script_setting("TEXGRAPH_HEAT_TEXTURE", "data:image/png;base64," + base64(png));
      heat_value_ = heat.get();
      heat_keep_ = heat;
    }
    texgraph::write_file_atomically(dir_ / "textures.js",
                                    heat ? heat_script_ : script_setting("TEXGRAPH_HEAT_TEXTURE", nullptr));
    model_json["heat_map"] = heat != nullptr;
  }
  json viewer_json = nullptr;
  if (viewer) {
    std::error_code ec;
    auto src = *viewer / kModelViewerFile, dst = dir_ / kModelViewerFile;
    if (!fs::exists(dst, ec) || fs::file_size(dst, ec) != fs::file_size(src, ec))
      texgraph::write_file_atomically(dst, read_file(src));
    for (auto* license : {"LICENSE", "../LICENSE"})
      if (fs::is_regular_file(*viewer / license, ec) && !fs::exists(dir_ / "model-viewer.LICENSE", ec))
        texgraph::write_file_atomically(dir_ / "model-viewer.LICENSE", read_file(*viewer / license));
    viewer_json = kModelViewerFile;
  }

  json run;
  run["graph"] = info.graph_file;
  run["description"] = graph.description();
  run["out_dir"] = out.string();
  run["sets"] = info.sets;
  run["threads"] = info.threads;
  run["total_seconds"] = result.total_seconds;
  run["computed"] = result.computed_count();
  run["hits"] = hits;
  run["version"] = texgraph::version();
  run["generation"] = generation_;
  run["watch"] = info.watch;
  auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  run["written"] = when;
  // A token that changes with every write, for the page's self-refresh in watch mode.
  const std::string token = fmt::format("{}-{}", now, generation_);
  run["token"] = token;

  json data = {{"run", run},
               {"nodes", nodes},
               {"outputs", graph.outputs()},
               {"contacts", contacts_table},
               {"warnings", warnings_json(result)},
               {"model", model_json},
               {"heat_legend", heat_legend(resolved, result)},
               {"model_viewer", viewer_json}};
  texgraph::write_file_atomically(dir_ / "data.js", script_setting("TEXGRAPH_REPORT", data));
  for (auto& [name, content] : embedded_files())
    if (name != "index.html") texgraph::write_file_atomically(dir_ / name, content);
  texgraph::write_file_atomically(dir_ / "index.html", embedded_files().at("index.html"));
  // Last: a watching page sees the new token only once everything it will load is in place.
  texgraph::write_file_atomically(dir_ / "version.js", script_setting("TEXGRAPH_REPORT_TOKEN", token));
  return dir_ / "index.html";
}

}  // namespace graphrun
