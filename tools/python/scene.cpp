#include "scene.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>

#include "scene/host_scene.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

namespace {

// A (n, width) C-contiguous copy of `obj` as T; a 1-D array is taken as (n, 1).
template <class T>
py::array_t<T, py::array::c_style | py::array::forcecast> rows(py::handle obj, py::ssize_t width,
                                                               const std::string& what) {
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error("texgraph: " + what + " must be a numpy array (or convertible to one)");
  const bool ok = width == 1 ? (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 1))
                             : (a.ndim() == 2 && a.shape(1) == width);
  if (!ok) throw py::value_error("texgraph: " + what + " must have shape (n, " + std::to_string(width) + ")");
  return a;
}

template <class V, class T>
std::vector<V> to_vector(const py::array_t<T, py::array::c_style | py::array::forcecast>& a) {
  static_assert(sizeof(V) % sizeof(T) == 0);
  std::vector<V> v(size_t(a.size()) * sizeof(T) / sizeof(V));
  std::memcpy(v.data(), a.data(), v.size() * sizeof(V));
  return v;
}

// The Python object: objects are collected, then built into a Scene on first use.
class PyScene {
 public:
  PyScene(double fps, std::vector<double> frames) : fps_(fps), frames_(std::move(frames)) {}

  void add_object(const std::string& name, py::handle positions, py::handle triangles, py::handle corners,
                  py::object uvs, py::object texture_uv, py::handle normals) {
    if (built_)
      throw py::value_error("texgraph: the scene is registered already; build a new one to change it");
    scene::HostObject o;
    o.name = name;
    const std::string what = "object '" + name + "': ";
    auto pos = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(positions);
    if (!pos || !((pos.ndim() == 2 && pos.shape(1) == 3) || (pos.ndim() == 3 && pos.shape(2) == 3)))
      throw py::value_error("texgraph: " + what +
                            "positions must have shape (points, 3) or (frames, points, 3)");
    const py::ssize_t nf = pos.ndim() == 3 ? pos.shape(0) : 1,
                      np = pos.ndim() == 3 ? pos.shape(1) : pos.shape(0);
    o.positions.resize(size_t(nf));
    for (py::ssize_t f = 0; f < nf; ++f) {
      o.positions[f].resize(size_t(np));
      std::memcpy(o.positions[f].data(), pos.data() + f * np * 3, size_t(np) * sizeof(glm::vec3));
    }
    o.triangles = to_vector<glm::uvec3>(rows<uint32_t>(triangles, 3, what + "triangles"));
    if (!corners.is_none())
      o.corner_points = to_vector<uint32_t>(rows<uint32_t>(corners, 1, what + "corners"));
    if (!uvs.is_none()) {
      if (!py::isinstance<py::dict>(uvs))
        throw py::type_error("texgraph: " + what + "uvs must be a dict name -> (corners, 2)");
      for (auto [k, v] : uvs.cast<py::dict>()) {
        o.uv_set_names.push_back(py::str(k));
        o.uv_sets.push_back(
            to_vector<glm::vec2>(rows<float>(v, 2, what + "uvs['" + o.uv_set_names.back() + "']")));
      }
    }
    if (!texture_uv.is_none()) {
      const std::string t = py::str(texture_uv);
      for (size_t k = 0; k < o.uv_set_names.size(); ++k)
        if (o.uv_set_names[k] == t) o.texture_uv_set = int(k);
      if (o.texture_uv_set < 0)
        throw py::value_error("texgraph: " + what + "texture_uv '" + t + "' is not among its uvs");
    } else if (!o.uv_sets.empty()) {
      o.texture_uv_set = 0;
    }
    if (!normals.is_none()) o.normals = to_vector<glm::vec3>(rows<float>(normals, 3, what + "normals"));
    objects_.push_back(std::move(o));
  }

  const std::shared_ptr<const scene::Scene>& built(const std::string& name) {
    if (!built_) {
      try {
        py::gil_scoped_release release;
        built_ = scene::build_host_scene(name, fps_, frames_, std::move(objects_));
      } catch (const SceneError& e) {
        throw py::value_error(std::string("texgraph: ") + e.what());
      }
      objects_.clear();
    }
    return built_;
  }
  bool is_built() const { return bool(built_); }
  std::vector<std::string> object_names() const {
    std::vector<std::string> n;
    if (built_)
      for (auto& node : built_->nodes) n.push_back(node.name);
    else
      for (auto& o : objects_) n.push_back(o.name);
    return n;
  }
  double fps() const { return fps_; }
  const std::vector<double>& frames() const { return frames_; }

 private:
  double fps_;
  std::vector<double> frames_;
  std::vector<scene::HostObject> objects_;
  std::shared_ptr<const scene::Scene> built_;
};

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<PyScene>(m, "Scene",
                      R"doc(A scene built from arrays by a host application, for graphs to read as host:NAME.

    s = texgraph.Scene(fps=24, frames=[1, 2, 3])
    s.add_object("plate", positions=P, triangles=T, corners=C, uvs={"UVMap": UV})
    texgraph.register_scene("blender", s)        # graphs: scene.load source "host:blender"

Positions are world space, (frames, points, 3) or (points, 3) for an object that does not move;
triangles index corners; corners (one point index per corner, default: corner i is point i) let UV
seams split corners but not points; uvs map a UV set's name to (corners, 2), V up; texture_uv names
the set the material's base colour reads (default: the first); normals are per corner (default:
computed). Between frames points move linearly.)doc")
      .def(py::init<double, std::vector<double>>(), py::kw_only(), py::arg("fps"), py::arg("frames"))
      .def("add_object", &PyScene::add_object, py::arg("name"), py::kw_only(), py::arg("positions"),
           py::arg("triangles"), py::arg("corners") = py::none(), py::arg("uvs") = py::none(),
           py::arg("texture_uv") = py::none(), py::arg("normals") = py::none())
      .def_property_readonly("objects", &PyScene::object_names)
      .def_property_readonly("fps", &PyScene::fps)
      .def_property_readonly("frames", &PyScene::frames)
      .def("__repr__", [](const PyScene& s) {
        return "<texgraph.Scene " + std::to_string(s.object_names().size()) + " objects, " +
               std::to_string(s.frames().size()) + " frames>";
      });

  m.def(
      "register_scene",
      [](const std::string& name, PyScene& s) {
        if (name.empty()) throw py::value_error("texgraph: a host scene needs a name");
        auto built = s.built(name);
        py::gil_scoped_release release;  // hashing the content reads every array once
        scene::register_host_scene(name, built);
      },
      py::arg("name"), py::arg("scene"),
      "Makes the scene readable by graphs as scene.load source \"host:NAME\" (replacing any scene of that "
      "name). Checks the arrays (ValueError naming the object) and hashes the content: scene.load's cache "
      "key "
      "follows it, so registering the same content again is a cache hit.");
  m.def("unregister_scene", &scene::unregister_host_scene, py::arg("name"),
        "Forgets a host scene; returns whether one was registered.");
  m.def("registered_scenes", &scene::host_scene_names, "names of the registered host scenes");
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
