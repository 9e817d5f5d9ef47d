#include "nodes.h"

#include <pybind11/stl.h>

#include "convert.h"
#include "errors.h"
#include "pyref.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace {

// The ComputeContext as Python sees it; valid only during the compute call that received it.
class PyContext {
 public:
  explicit PyContext(ComputeContext* ctx) : ctx_(ctx) {}
  ComputeContext& ctx() const {
    if (!ctx_) throw std::runtime_error("texgraph: a ComputeContext is only valid inside its compute call");
    return *ctx_;
  }
  void invalidate() { ctx_ = nullptr; }

 private:
  ComputeContext* ctx_;
};

ParamType param_type(const std::string& name) {
  static const std::map<std::string, ParamType> types = {{"bool", ParamType::Bool},
                                                         {"int", ParamType::Int},
                                                         {"float", ParamType::Float},
                                                         {"string", ParamType::String},
                                                         {"enum", ParamType::Enum},
                                                         {"input_path", ParamType::InputPath},
                                                         {"output_path", ParamType::OutputPath},
                                                         {"int_pair", ParamType::IntPair},
                                                         {"float_list", ParamType::FloatList},
                                                         {"string_list", ParamType::StringList},
                                                         {"json", ParamType::Json}};
  auto it = types.find(name);
  if (it == types.end()) {
    std::vector<std::string> names;
    for (auto& [n, _] : types) names.push_back(n);
    std::string hint = did_you_mean(name, names);
    throw py::value_error("texgraph: unknown param type '" + name + "'" +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  return it->second;
}

template <class T>
T get(const py::dict& d, const char* key, T fallback) {
  return d.contains(key) ? d[key].cast<T>() : fallback;
}

PortSpec port_spec(py::handle h) {
  PortSpec p;
  if (py::isinstance<py::dict>(h)) {
    auto d = h.cast<py::dict>();
    p.name = d["name"].cast<std::string>();
    p.type = get<std::string>(d, "type", "any");
    p.doc = get<std::string>(d, "doc", "");
    p.required = get<bool>(d, "required", true);
    p.multi = get<bool>(d, "multi", false);
    return p;
  }
  auto t = h.cast<py::tuple>();
  if (t.size() < 1 || t.size() > 3)
    throw py::value_error("texgraph: a port is (name[, type[, doc]]) or a dict");
  p.name = t[0].cast<std::string>();
  p.type = t.size() > 1 ? t[1].cast<std::string>() : "any";
  p.doc = t.size() > 2 ? t[2].cast<std::string>() : "";
  return p;
}

ParamSpec param_spec(py::handle h) {
  ParamSpec p;
  if (py::isinstance<py::dict>(h)) {
    auto d = h.cast<py::dict>();
    p.name = d["name"].cast<std::string>();
    p.type = param_type(get<std::string>(d, "type", "float"));
    p.default_value = d.contains("default") ? to_param(d["default"]) : ParamValue();
    p.doc = get<std::string>(d, "doc", "");
    if (d.contains("min") && !d["min"].is_none()) p.min = d["min"].cast<double>();
    if (d.contains("max") && !d["max"].is_none()) p.max = d["max"].cast<double>();
    p.choices = get<std::vector<std::string>>(d, "choices", {});
    p.size = get<size_t>(d, "size", 0);
    return p;
  }
  auto t = h.cast<py::tuple>();
  if (t.size() < 3 || t.size() > 4)
    throw py::value_error("texgraph: a param is (name, type, default[, doc]) or a dict");
  p.name = t[0].cast<std::string>();
  p.type = param_type(t[1].cast<std::string>());
  p.default_value = to_param(t[2]);
  p.doc = t.size() > 3 ? t[3].cast<std::string>() : "";
  return p;
}

CachePolicy cache_policy(const std::string& s) {
  if (s == "memory") return CachePolicy::Memory;
  if (s == "disk") return CachePolicy::Disk;
  if (s == "none") return CachePolicy::None;
  throw py::value_error("texgraph: cache must be 'memory', 'disk' or 'none'");
}

// Runs the Python compute with the GIL and turns its exceptions into the ones nodes throw.
void run_python_compute(const PyRef& fn, ComputeContext& ctx) {
  py::gil_scoped_acquire gil;
  auto pyctx = std::make_shared<PyContext>(&ctx);
  struct Invalidate {
    PyContext& c;
    ~Invalidate() { c.invalidate(); }
  } guard{*pyctx};
  try {
    fn.get()(pyctx);
  } catch (py::error_already_set& e) {
    if (e.matches(error_class("Cancelled"))) throw CancelledError();
    std::string message = py::str(e.value());
    if (e.matches(error_class("NodeError"))) {
      std::string param = py::hasattr(e.value(), "param") ? py::str(e.value().attr("param")) : py::str("");
      throw NodeError(param, message);
    }
    std::string type = py::str(e.type().attr("__name__"));
    throw std::runtime_error(type + ": " + message);
  }
}

// The parts of a code object that decide what it computes: bytecode, names, constants (nested code, such
// as a lambda's, recursively). Not marshal's bytes: they depend on reference counts at the time.
void append_code(py::handle code, std::string& out) {
  out += code.attr("co_code").cast<std::string>();
  out += py::repr(code.attr("co_names")).cast<std::string>();
  for (py::handle c : code.attr("co_consts")) {
    if (py::hasattr(c, "co_code"))
      append_code(c, out);
    else
      out += py::repr(c).cast<std::string>() + "\x1f";
  }
}

// A stable hash of a Python function's code ("" for a callable without __code__). Python's own hash() of
// code is randomised per process.
std::string code_salt(const py::object& compute) {
  if (!py::hasattr(compute, "__code__")) return "";
  std::string text;
  append_code(compute.attr("__code__"), text);
  py::object digest = py::module_::import("hashlib").attr("sha256")(py::bytes(text));
  return "py:" + digest.attr("hexdigest")().cast<std::string>().substr(0, 32);
}

}  // namespace

void bind_nodes(py::module_& m) {
  py::class_<PyContext, std::shared_ptr<PyContext>>(m, "ComputeContext",
                                                    "What a Python node's compute(ctx) reads and writes.")
      .def_property_readonly("node_id", [](const PyContext& c) { return c.ctx().node_id(); })
      .def_property_readonly(
          "params", [](const PyContext& c) { return from_json(c.ctx().params().all()); },
          "the resolved params (defaults filled in, paths resolved) as a dict")
      .def(
          "param",
          [](const PyContext& c, const std::string& name) { return from_json(c.ctx().params().raw(name)); },
          py::arg("name"))
      .def(
          "input",
          [](const PyContext& c, const std::string& port) { return from_value(c.ctx().input(port)); },
          py::arg("port"), "the value on an input port (None if an optional port is unconnected)")
      .def(
          "inputs",
          [](const PyContext& c, const std::string& port) {
            py::list l;
            for (auto& v : c.ctx().inputs(port)) l.append(from_value(v));
            return l;
          },
          py::arg("port"), "all values on a multi port, in the graph's order")
      .def(
          "set_output",
          [](const PyContext& c, const std::string& port, py::handle value) {
            c.ctx().set_output(port, to_value(value));
          },
          py::arg("port"), py::arg("value"),
          "a float, a numpy array (H, W) or (H, W, C) (a data image, copied), a texgraph.Image or a "
          "texgraph.Value")
      .def(
          "progress", [](const PyContext& c, double f) { c.ctx().progress(f); }, py::arg("fraction"))
      .def_property_readonly("cancelled", [](const PyContext& c) { return c.ctx().cancelled(); })
      .def(
          "check_cancelled", [](const PyContext& c) { c.ctx().check_cancelled(); },
          "raises texgraph.Cancelled if the evaluation is being cancelled")
      .def(
          "check_image_size",
          [](const PyContext& c, const std::string& param, int64_t w, int64_t h, int64_t ch) {
            c.ctx().check_image_size(param, w, h, ch);
          },
          py::arg("param"), py::arg("width"), py::arg("height"), py::arg("channels"))
      .def_property_readonly("out_dir", [](const PyContext& c) { return c.ctx().out_dir().string(); });

  m.def(
      "register_node_type",
      [](const std::string& type, py::object compute, py::list inputs, py::list outputs, py::list params,
         const std::string& doc, int version, const std::string& cache, std::optional<std::string> salt,
         bool replace, bool persist) {
        if (!PyCallable_Check(compute.ptr())) throw py::type_error("texgraph: compute must be callable");
        NodeSpec spec;
        spec.type = type;
        spec.doc = doc;
        spec.version = version;
        spec.cache = cache_policy(cache);
        for (auto p : inputs) spec.inputs.push_back(port_spec(p));
        for (auto p : outputs) spec.outputs.push_back(port_spec(p));
        for (auto p : params) spec.params.push_back(param_spec(p));
        if (spec.outputs.empty()) throw py::value_error("texgraph: a node type needs at least one output");
        HostTypeOptions options;
        options.salt = salt ? *salt : code_salt(compute);
        options.replace = replace;
        options.persist = persist;
        try {
          register_node_type(
              std::move(spec),
              [fn = PyRef(std::move(compute))](ComputeContext& ctx) { run_python_compute(fn, ctx); },
              options);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(std::string("texgraph: ") + e.what());
        }
      },
      py::arg("type"), py::arg("compute"), py::kw_only(), py::arg("inputs") = py::list(),
      py::arg("outputs") = py::list(), py::arg("params") = py::list(), py::arg("doc") = "",
      py::arg("version") = 1, py::arg("cache") = "memory", py::arg("salt") = py::none(),
      py::arg("replace") = false, py::arg("persist") = false,
      R"doc(Registers a node type implemented in Python, usable from graph files like a built-in one.

compute(ctx) gets a texgraph.ComputeContext and must set every output. Ports are (name, type[, doc])
or dicts {name, type, doc, required, multi}; params are (name, type, default[, doc]) or dicts
{name, type, default, doc, min, max, choices, size}, type one of bool int float string enum input_path
output_path int_pair float_list string_list json. cache is 'memory' (default), 'disk' or 'none'.

The cache key includes the type, version, params, inputs and `salt`, the identity of the implementation:
by default a SHA-256 of compute's code object (its bytecode and constants, not the functions it calls or
globals it reads), so editing compute's body invalidates its cached values; pass a salt (your plug-in's
version) to decide yourself. Values are cached in memory only unless persist=True (then cache='disk'
reaches the disk cache other processes share). Registering an existing type name raises ValueError
unless replace=True.)doc");
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
