#include "convert.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

json to_json(py::handle obj) {
  if (obj.is_none()) return nullptr;
  if (PyBool_Check(obj.ptr())) return obj.cast<bool>();
  if (PyLong_Check(obj.ptr())) return obj.cast<int64_t>();
  if (PyFloat_Check(obj.ptr())) return obj.cast<double>();
  if (PyUnicode_Check(obj.ptr())) return obj.cast<std::string>();
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    json a = json::array();
    for (auto item : obj) a.push_back(to_json(item));
    return a;
  }
  if (py::isinstance<py::dict>(obj)) {
    json o = json::object();
    for (auto [k, v] : obj.cast<py::dict>()) {
      if (!PyUnicode_Check(k.ptr())) throw py::type_error("texgraph: dict keys must be str");
      o[k.cast<std::string>()] = to_json(v);
    }
    return o;
  }
  if (py::isinstance<py::array>(obj)) return to_json(obj.attr("tolist")());
  if (py::hasattr(obj, "__fspath__"))
    return py::module_::import("os").attr("fspath")(obj).cast<std::string>();
  // numpy scalars: integers have __index__, floating types __float__.
  if (py::hasattr(obj, "__index__")) return obj.attr("__index__")().cast<int64_t>();
  if (py::hasattr(obj, "__float__")) return obj.attr("__float__")().cast<double>();
  throw py::type_error("texgraph: cannot use a " + std::string(py::str(obj.get_type().attr("__name__"))) +
                       " as a param value (use None, bool, int, float, str, list or dict)");
}

py::object from_json(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
      return py::int_(j.get<int64_t>());
    case json::value_t::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case json::value_t::number_float:
      return py::float_(j.get<double>());
    case json::value_t::string:
      return py::str(j.get<std::string>());
    case json::value_t::array: {
      py::list l;
      for (auto& e : j) l.append(from_json(e));
      return l;
    }
    case json::value_t::object: {
      py::dict d;
      for (auto& [k, v] : j.items()) d[py::str(k)] = from_json(v);
      return d;
    }
    default:
      return py::none();
  }
}

namespace {

// Keeps a value alive for as long as a numpy array looks into it.
py::capsule keep_alive(ValuePtr v) {
  return py::capsule(new ValuePtr(std::move(v)), [](void* p) { delete static_cast<ValuePtr*>(p); });
}

template <class T, class A>
py::array view(const ValuePtr& owner, const std::vector<T, A>& v, std::vector<py::ssize_t> inner = {}) {
  using Scalar = std::conditional_t<std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3>, float,
                                    std::conditional_t<std::is_same_v<T, glm::uvec3>, uint32_t, T>>;
  std::vector<py::ssize_t> shape{py::ssize_t(v.size())};
  shape.insert(shape.end(), inner.begin(), inner.end());
  py::array a(py::dtype::of<Scalar>(), shape, reinterpret_cast<const Scalar*>(v.data()), keep_alive(owner));
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

const char* role_name(ImageRole r) { return r == ImageRole::Color ? "color" : "data"; }

std::shared_ptr<Image> image_from_array(py::handle obj, ImageRole role) {
  auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error("texgraph: an image must be a numpy array of shape (H, W) or (H, W, C)");
  if (a.ndim() != 2 && a.ndim() != 3)
    throw py::value_error("texgraph: an image array must have shape (H, W) or (H, W, C), got " +
                          std::to_string(a.ndim()) + " dimensions");
  const auto h = a.shape(0), w = a.shape(1), c = a.ndim() == 3 ? a.shape(2) : 1;
  if (h < 1 || w < 1 || c < 1 || c > 4)
    throw py::value_error("texgraph: an image array needs H, W >= 1 and 1 to 4 channels");
  ImageBuffer b{int(w), int(h), int(c)};
  std::memcpy(b.pixels.data(), a.data(), b.pixels.size() * sizeof(float));
  return std::make_shared<Image>(std::move(b), role);
}

}  // namespace

py::array tile_array(const std::shared_ptr<const Image>& image, size_t tile) {
  const ImageBuffer& b = image->tiles.at(tile).buffer;
  py::array a(py::dtype::of<float>(), std::vector<py::ssize_t>{b.height, b.width, b.channels},
              b.pixels.data(), keep_alive(image));
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::object from_value(const ValuePtr& value) {
  if (!value) return py::none();
  if (auto n = std::dynamic_pointer_cast<const Number>(value)) return py::float_(n->value);
  if (auto img = std::dynamic_pointer_cast<const Image>(value)) return py::cast(PyImage{img});
  if (auto c = std::dynamic_pointer_cast<const Contacts>(value)) {
    py::dict d;
    d["uv"] = view(value, c->uv, {2});
    d["position"] = view(value, c->position, {3});
    d["triangle"] = view(value, c->triangle);
    d["distance"] = view(value, c->distance);
    d["time"] = view(value, c->time);
    d["point_id"] = view(value, c->point_id);
    d["pair"] = view(value, c->pair);
    d["depth"] = view(value, c->depth);
    d["wear"] = view(value, c->wear);
    d["direction"] = view(value, c->direction, {2});
    d["previous"] = view(value, c->previous);
    d["threshold"] = c->threshold;
    return d;
  }
  if (auto u = std::dynamic_pointer_cast<const UvLayout>(value)) {
    py::dict d;
    d["uv"] = view(value, u->uv, {2});
    d["triangles"] = view(value, u->triangles, {3});
    d["island"] = view(value, u->island);
    return d;
  }
  if (auto j = std::dynamic_pointer_cast<const JsonValue>(value)) return from_json(j->doc);
  if (auto f = std::dynamic_pointer_cast<const WrittenFiles>(value)) {
    py::list l;
    for (auto& file : f->files) l.append(file.path);
    return l;
  }
  if (auto set = std::dynamic_pointer_cast<const PartSet>(value)) {  // a value per part: {name: value}
    py::dict d;
    for (auto& part : set->parts) d[py::str(part.name)] = from_value(part.value);
    return d;
  }
  return py::cast(PyValue{value});
}

ValuePtr to_value(py::handle obj) {
  if (py::isinstance<PyImage>(obj)) return obj.cast<const PyImage&>().image;
  if (py::isinstance<PyValue>(obj)) return obj.cast<const PyValue&>().value;
  if (PyBool_Check(obj.ptr()) || PyLong_Check(obj.ptr()) || PyFloat_Check(obj.ptr()))
    return std::make_shared<Number>(obj.cast<double>());
  if (py::isinstance<py::array>(obj)) {
    if (py::array(py::reinterpret_borrow<py::array>(obj)).ndim() == 0)
      return std::make_shared<Number>(obj.attr("__float__")().cast<double>());
    return image_from_array(obj, ImageRole::Data);
  }
  if (py::hasattr(obj, "__float__") && !py::hasattr(obj, "__len__"))
    return std::make_shared<Number>(obj.attr("__float__")().cast<double>());
  throw py::type_error("texgraph: cannot output a " + std::string(py::str(obj.get_type().attr("__name__"))) +
                       " (use a float, a numpy array (H, W[, C]) or a texgraph.Image)");
}

void bind_values(py::module_& m) {
  py::class_<PyValue>(m, "Value", "A value of a type Python has no conversion for (passed on as it is).")
      .def_property_readonly("type_name", [](const PyValue& v) { return v.value->type_name(); })
      .def_property_readonly("summary", [](const PyValue& v) { return v.value->summary(); })
      .def("__repr__", [](const PyValue& v) {
        return "<texgraph.Value " + v.value->type_name() + ": " + v.value->summary() + ">";
      });

  py::class_<PyImage>(m, "Image", R"doc(An image value: one or more UDIM tiles of float32 pixels.

Arrays are (height, width, channels), row 0 at the top, read-only views of the evaluated value
(no copy). Colour images hold linear-light values; data images hold their numbers as they are.
np.asarray(image) is the first tile.)doc")
      .def(py::init([](py::handle array, const std::string& role) {
             if (role != "data" && role != "color")
               throw py::value_error("texgraph: role must be 'data' or 'color'");
             return PyImage{image_from_array(array, role == "color" ? ImageRole::Color : ImageRole::Data)};
           }),
           py::arg("pixels"), py::arg("role") = "data",
           "An image of one tile (UDIM 1001) copied from an (H, W[, C]) array.")
      .def_property_readonly("width", [](const PyImage& i) { return i.image->first().width; })
      .def_property_readonly("height", [](const PyImage& i) { return i.image->first().height; })
      .def_property_readonly("channels", [](const PyImage& i) { return i.image->first().channels; })
      .def_property_readonly("role", [](const PyImage& i) { return role_name(i.image->role); })
      .def_property_readonly("udims",
                             [](const PyImage& i) {
                               std::vector<int> u;
                               for (auto& t : i.image->tiles) u.push_back(t.udim);
                               return u;
                             })
      .def_property_readonly(
          "pixels", [](const PyImage& i) { return tile_array(i.image, 0); },
          "the first tile as a read-only (H, W, C) float32 array")
      .def(
          "tile",
          [](const PyImage& i, int udim) {
            for (size_t t = 0; t < i.image->tiles.size(); ++t)
              if (i.image->tiles[t].udim == udim) return tile_array(i.image, t);
            throw py::key_error("texgraph: the image has no tile " + std::to_string(udim));
          },
          py::arg("udim") = 1001, "one UDIM tile as a read-only (H, W, C) float32 array")
      .def(
          "__array__",
          [](const PyImage& i, py::object dtype) {
            py::object a = tile_array(i.image, 0);
            return dtype.is_none() ? a : a.attr("astype")(dtype);
          },
          py::arg("dtype") = py::none())
      .def("__repr__", [](const PyImage& i) { return "<texgraph.Image " + i.image->summary() + ">"; });
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
