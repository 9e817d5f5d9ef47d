// `import texgraph`: load a graph, set its parameters, evaluate outputs in memory (images as numpy
// arrays), and define node types in Python. See tools/python/README.md for a tour.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>

#include "builder.h"
#include "convert.h"
#include "errors.h"
#include "evaluate.h"
#include "nodes.h"
#include "pyref.h"
#include "scene.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {
namespace {

py::dict parameter_dict(const GraphParameter& p) {
  py::dict d;
  d["default"] = from_json(p.default_value);
  d["value"] = from_json(p.value);
  d["bind"] = p.bind;
  d["doc"] = p.doc;
  d["min"] = p.min ? py::object(py::float_(*p.min)) : py::none();
  d["max"] = p.max ? py::object(py::float_(*p.max)) : py::none();
  py::list choices;
  for (auto& c : p.choices) choices.append(from_json(c));
  d["choices"] = choices;
  return d;
}

py::dict node_dict(const NodeInstance& n) {
  py::dict d;
  d["type"] = n.type;
  d["params"] = from_json(n.params);
  py::dict inputs;
  for (auto& [port, sources] : n.inputs) {
    py::list l;
    for (auto& s : sources) l.append(s.port.empty() ? s.node : s.node + "." + s.port);
    inputs[py::str(port)] = l;
  }
  d["inputs"] = inputs;
  d["doc"] = n.doc;
  return d;
}

const char* level_name(LogLevel l) {
  switch (l) {
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warning:
      return "warning";
    case LogLevel::Error:
      return "error";
  }
  return "info";
}

std::atomic<bool> g_python_log_callback{false};

// The value on `port`, or with an empty port on the node's first output in its spec's order (as
// "node" means in graph files; EvalResult::value("node") takes the alphabetically first port).
py::object result_value(const EvalResult& r, const std::string& node, std::string port) {
  if (!r.values.count(node)) throw py::key_error("texgraph: '" + node + "' was not an evaluated output");
  if (port.empty())
    for (auto& s : r.nodes)
      if (s.id == node)
        if (const NodeType* t = find_node_type(s.type); t && !t->spec.outputs.empty())
          port = t->spec.outputs[0].name;
  ValuePtr v = r.value(node, port);
  if (!v) throw py::key_error("texgraph: node '" + node + "' has no output '" + port + "'");
  return from_value(v);
}

std::filesystem::path default_out_dir(const Graph& g) {
  std::string stem = std::filesystem::path(g.file()).stem().string();
  if (stem.empty() || stem.find('<') != std::string::npos) stem = "graph";
  return std::filesystem::current_path() / "out" / stem;
}

}  // namespace
}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph

    using namespace texgraph;
using namespace texgraph::python;

PYBIND11_MODULE(texgraph, m) {
  m.doc() =
      R"doc(texgraph: node graphs of texture operations (scratch maps from animation), embedded in Python.

    g = texgraph.Graph.load_file("scratch_default.json")      # or Graph.load_string(text)
    g.set("threshold", 2.0)                                   # a graph parameter, or "node.param"
    ev = texgraph.Evaluator(use_disk=False)                   # owns the in-process cache
    r = ev.evaluate(g, outputs=["smooth"])                    # in memory: nothing is written
    density = r["smooth"].pixels                              # numpy float32 (height, width, channels)

Errors are texgraph.GraphError (invalid graph), texgraph.ComputeError (a node failed) and
texgraph.Cancelled, with the messages graphrun prints. The GIL is released while evaluating.)doc";
  m.attr("__version__") = texgraph::version();
  bind_errors(m);
  bind_values(m);
  bind_nodes(m);
  bind_scene(m);
  bind_builder(m);

  py::class_<CancelToken>(m, "CancelToken",
                          "Cancel an evaluation from any thread; it stops within about a second.")
      .def(py::init<>())
      .def("cancel", &CancelToken::cancel)
      .def("reset", &CancelToken::reset)
      .def_property_readonly("cancelled", &CancelToken::cancelled);

  py::class_<Graph>(m, "Graph", "A graph document: its parameters, nodes and outputs.")
      .def_static(
          "load_file",
          [](const std::filesystem::path& path) {
            py::gil_scoped_release release;
            return Graph::load_file(path);
          },
          py::arg("path"), "Loads a graph file. Raises GraphError.")
      .def_static(
          "load_string",
          [](const std::string& text, const std::filesystem::path& base_dir, const std::string& name) {
            py::gil_scoped_release release;
            return Graph::load_string(text, base_dir, name);
          },
          py::arg("text"), py::arg("base_dir") = ".", py::arg("name") = "<string>",
          "Parses a graph from JSON text; relative paths resolve against base_dir; name is used in messages.")
      .def_property_readonly("file", &Graph::file)
      .def_property_readonly("base_dir", &Graph::base_dir)
      .def_property_readonly("description", &Graph::description)
      .def_property_readonly(
          "parameters",
          [](const Graph& g) {
            py::dict d;
            for (auto& [name, p] : g.parameters()) d[py::str(name)] = parameter_dict(p);
            return d;
          },
          "exposed parameters: name -> {default, value, bind, doc, min, max, choices}")
      .def_property_readonly(
          "nodes",
          [](const Graph& g) {
            py::dict d;
            for (auto& [id, n] : g.nodes()) d[py::str(id)] = node_dict(n);
            return d;
          },
          "node id -> {type, params (as written, plus values set), inputs, doc}")
      .def_property_readonly("outputs", &Graph::outputs)
      .def(
          "set",
          [](Graph& g, const std::string& name, py::handle value) {
            ParamValue v = to_param(value);
            py::gil_scoped_release release;
            g.set(name, v);
          },
          py::arg("name"), py::arg("value"),
          "Sets a graph parameter (NAME) or any node param (node.param). Raises GraphError for an unknown "
          "name; "
          "types and ranges are checked when evaluating.")
      .def(
          "set_assignment",
          [](Graph& g, const std::string& a) {
            py::gil_scoped_release release;
            g.set_assignment(a);
          },
          py::arg("assignment"), "NAME=VALUE as given to graphrun --set.")
      .def(
          "set_outputs",
          [](Graph& g, std::vector<std::string> outputs) {
            py::gil_scoped_release release;
            g.set_outputs(std::move(outputs));
          },
          py::arg("outputs"), "Evaluate these nodes instead of the graph's outputs.")
      .def(
          "validate",
          [](const Graph& g) {
            py::gil_scoped_release release;
            g.resolve(default_out_dir(g));
          },
          "Raises GraphError listing every problem; computes nothing.")
      .def("copy", [](const Graph& g) { return Graph(g); })
      .def("__repr__", [](const Graph& g) {
        return "<texgraph.Graph " + g.file() + ": " + std::to_string(g.nodes().size()) + " nodes>";
      });

  py::class_<EvalResult>(m, "Result", "What an evaluation produced and what it computed.")
      .def_property_readonly(
          "values",
          [](const EvalResult& r) {
            py::dict d;
            for (auto& [node, ports] : r.values) {
              py::dict p;
              for (auto& [port, v] : ports) p[py::str(port)] = from_value(v);
              d[py::str(node)] = p;
            }
            return d;
          },
          "output node id -> port -> value")
      .def(
          "value",
          [](const EvalResult& r, const std::string& node, const std::string& port) {
            return result_value(r, node, port);
          },
          py::arg("node"), py::arg("port") = "", "the value on one output port (default: the node's first)")
      .def("__getitem__",
           [](const EvalResult& r, const std::string& node) { return result_value(r, node, ""); })
      .def("__contains__",
           [](const EvalResult& r, const std::string& node) { return r.values.count(node) > 0; })
      .def_property_readonly(
          "nodes",
          [](const EvalResult& r) {
            py::list l;
            for (auto& n : r.nodes) {
              py::dict d;
              d["id"] = n.id;
              d["type"] = n.type;
              d["seconds"] = n.seconds;
              d["computed"] = n.computed;
              d["source"] = n.source;
              d["bytes"] = n.bytes;
              d["summary"] = n.summary;
              l.append(d);
            }
            return l;
          },
          "every node the outputs depend on, in topological order: {id, type, seconds, computed, source, "
          "bytes, "
          "summary}")
      .def_property_readonly(
          "warnings",
          [](const EvalResult& r) {
            py::list l;
            for (auto& w : r.warnings) {
              py::dict d;
              d["node"] = w.node;
              d["type"] = w.type;
              d["message"] = w.message;
              l.append(d);
            }
            return l;
          },
          "results that are probably not what was meant (zero contacts, frames past the animation): "
          "[{node, type, message}], replayed on cache hits")
      .def_property_readonly(
          "computed",
          [](const EvalResult& r) {
            std::vector<std::string> ids;
            for (auto& n : r.nodes)
              if (n.computed) ids.push_back(n.id);
            return ids;
          },
          "ids of the nodes computed in this evaluation (the others were cache hits or not needed)")
      .def_property_readonly("computed_count", &EvalResult::computed_count)
      .def_property_readonly("total_seconds", [](const EvalResult& r) { return r.total_seconds; });

  py::class_<Evaluator>(
      m, "Evaluator",
      "Evaluates graphs; owns the in-process cache, so evaluating again after a change recomputes "
      "only what the change affects.")
      .def(py::init([](std::optional<std::filesystem::path> cache_dir, bool use_disk,
                       uint64_t disk_budget_bytes, uint64_t memory_budget_bytes) {
             CacheOptions c;
             c.use_disk = use_disk;
             if (cache_dir) c.disk_dir = *cache_dir;
             c.disk_budget_bytes = disk_budget_bytes;
             c.memory_budget_bytes = memory_budget_bytes;
             return std::make_unique<Evaluator>(c);
           }),
           py::kw_only(), py::arg("cache_dir") = py::none(), py::arg("use_disk") = true,
           py::arg("disk_budget_bytes") = CacheOptions{}.disk_budget_bytes,
           py::arg("memory_budget_bytes") = 0,
           "cache_dir defaults to $XDG_CACHE_HOME/texgraph; use_disk=False keeps the cache in memory only; a "
           "memory budget of 0 is a quarter of physical memory.")
      .def(
          "evaluate",
          [](Evaluator& ev, const Graph& graph, std::optional<std::vector<std::string>> outputs,
             std::optional<std::filesystem::path> out_dir, int threads, py::object progress,
             py::object on_node, const CancelToken* cancel, int64_t max_image_pixels, bool allow_outside_out,
             bool dry_run) {
            if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
              throw py::type_error("texgraph: progress must be callable(node, fraction)");
            if (!on_node.is_none() && !PyCallable_Check(on_node.ptr()))
              throw py::type_error("texgraph: on_node must be callable(event)");
            Graph g = graph;  // a snapshot: other Python threads may change `graph` meanwhile
            ResolvedGraph resolved;
            {
              py::gil_scoped_release release;
              if (outputs) g.set_outputs(*outputs);
              resolved = g.resolve(out_dir ? *out_dir : default_out_dir(g), allow_outside_out);
            }
            EvalOptions opt;
            opt.threads = threads;
            opt.max_image_pixels = max_image_pixels;
            opt.dry_run = dry_run;
            return evaluate_from_python(ev, resolved, opt, progress, on_node, cancel);
          },
          py::arg("graph"), py::kw_only(), py::arg("outputs") = py::none(), py::arg("out_dir") = py::none(),
          py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("on_node") = py::none(),
          py::arg("cancel") = nullptr, py::arg("max_image_pixels") = EvalOptions{}.max_image_pixels,
          py::arg("allow_outside_out") = false, py::arg("dry_run") = false,
          R"doc(Evaluates the graph's outputs (or `outputs`, node ids) and returns a Result.

Only file-writing nodes among the evaluated ones write files, under out_dir (default ./out/<graph stem>),
so outputs=[...] naming in-memory nodes writes nothing. progress(node, fraction) and on_node(event) are
called on this thread (the one calling evaluate), in the order things happened. An event is a dict
{kind, node, type, seconds, computed, source}: kind "started" before a node computes, "finished" for
every node the outputs need, with source "computed", "memory", "disk" or "shared" (computed meanwhile
by a concurrent evaluation on this Evaluator). An exception from a callback stops the evaluation and
is raised here. cancel is a texgraph.CancelToken; Ctrl-C also cancels. Raises GraphError, ComputeError or
Cancelled.)doc")
      .def_static("default_cache_dir", &Evaluator::default_cache_dir);

  m.def(
      "set_log_callback",
      [](py::object callback) {
        if (callback.is_none()) {
          set_log_callback(nullptr);
          g_python_log_callback = false;
          return;
        }
        if (!PyCallable_Check(callback.ptr()))
          throw py::type_error("texgraph: the log callback must be callable");
        set_log_callback([ref = PyRef(std::move(callback))](LogLevel level, const std::string& message) {
          if (interpreter_finalizing()) return;
          py::gil_scoped_acquire gil;
          try {
            ref.get()(level_name(level), message);
          } catch (py::error_already_set& e) {
            e.discard_as_unraisable("texgraph log callback");
          }
        });
        g_python_log_callback = true;
      },
      py::arg("callback"),
      "Routes texgraph's messages to callback(level, message), level one of debug info warning error "
      "(e.g. into the logging module); None restores stderr. May be called from worker threads.");
  m.def(
      "set_log_level",
      [](const std::string& level) {
        if (level == "debug") return set_log_level(LogLevel::Debug);
        if (level == "info") return set_log_level(LogLevel::Info);
        if (level == "warning") return set_log_level(LogLevel::Warning);
        if (level == "error") return set_log_level(LogLevel::Error);
        throw py::value_error("texgraph: level must be debug, info, warning or error");
      },
      py::arg("level"));
  m.def(
      "node_types",
      [] {
        std::vector<std::string> names;
        for (auto* t : all_node_types()) names.push_back(t->spec.type);
        return names;
      },
      "every registered node type, sorted");
  m.def(
      "describe_node_type",
      [](const std::string& type) {
        const NodeType* t = find_node_type(type);
        if (!t) throw py::key_error("texgraph: unknown node type '" + type + "'");
        return describe_node_type(*t);
      },
      py::arg("type"), "the text of graphrun --describe TYPE");
  m.def(
      "graph_schema", [] { return from_json(graph_json_schema()); }, "the JSON Schema of graph files");
  m.def(
      "find_graph_file", [](const std::string& name) { return find_graph_file(name); }, py::arg("name"),
      "a bare graph name looked up in the working folder, then the shipped graphs");
  m.def("shipped_graph_dirs", &shipped_graph_dirs);

  // Python objects held by the registry and the logger must be let go while the interpreter still runs.
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    if (g_python_log_callback) set_log_callback(nullptr);
    interpreter_finalizing() = true;
  }));
}
