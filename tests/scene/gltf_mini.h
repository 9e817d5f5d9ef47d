#pragma once
// A deliberately tiny, independent glTF reader for the conformance tests: JSON via nlohmann, buffers
// from data: URIs or .bin files, accessors of float / unsigned byte / unsigned short components
// with byte strides. Plus the glTF 2.0 specification's interpolation arithmetic (Appendix C),
// written out here from the spec, not shared with the code under test.
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gltf_mini {

// Accessor component types, as glTF 2.0 numbers them.
constexpr int kUnsignedShort = 5123, kFloat = 5126;

using json = nlohmann::json;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string unbase64(const std::string& s) {
  static const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int val = 0, bits = -8;
  for (char c : s) {
    const size_t i = abc.find(c);
    if (i == std::string::npos) continue;  // '=' and whitespace
    val = (val << 6) + int(i);
    bits += 6;
    if (bits >= 0) {
      out.push_back(char((val >> bits) & 0xFF));
      bits -= 8;
    }
  }
  return out;
}

struct File {
  json j;
  std::vector<std::string> buffers;

  explicit File(const std::string& path) {
    j = json::parse(slurp(path));
    const std::string dir = path.substr(0, path.find_last_of('/') + 1);
    for (const auto& b : j["buffers"]) {
      const std::string uri = b["uri"];
      if (uri.rfind("data:", 0) == 0)
        buffers.push_back(unbase64(uri.substr(uri.find(',') + 1)));
      else
        buffers.push_back(slurp(dir + uri));
    }
  }

  // Accessor as a flat list of doubles (components per element = width()).
  std::vector<double> accessor(int index) const {
    const json& a = j["accessors"][index];
    const json& bv = j["bufferViews"][a["bufferView"].get<int>()];
    const std::string& buf = buffers[bv.value("buffer", 0)];
    const std::string type = a["type"];
    const int n = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    const int ct = a["componentType"];
    const size_t cs = ct == kFloat ? 4 : ct == kUnsignedShort ? 2 : 1;
    const size_t stride = bv.value("byteStride", 0) ? size_t(bv["byteStride"].get<int>()) : cs * size_t(n);
    const size_t base = size_t(bv.value("byteOffset", 0)) + size_t(a.value("byteOffset", 0));
    std::vector<double> out;
    for (int e = 0; e < a["count"].get<int>(); ++e)
      for (int c = 0; c < n; ++c) {
        const char* p = buf.data() + base + size_t(e) * stride + size_t(c) * cs;
        if (ct == kFloat) {
          float f;
          std::memcpy(&f, p, 4);
          out.push_back(f);
        } else if (ct == kUnsignedShort) {
          uint16_t u;
          std::memcpy(&u, p, 2);
          out.push_back(u);
        } else {
          out.push_back(static_cast<unsigned char>(*p));
        }
      }
    return out;
  }
};

using Vec = std::vector<double>;
using Mat = std::array<double, 16>;  // column-major, like glTF

inline Mat identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

inline Mat mul(const Mat& a, const Mat& b) {
  Mat r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
      r[c * 4 + rr] = s;
    }
  return r;
}

// glTF: M = T * R * S, quaternion (x, y, z, w).
inline Mat trs(const Vec& t, const Vec& q, const Vec& s) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  Mat m = {1 - 2 * (y * y + z * z),
           2 * (x * y + z * w),
           2 * (x * z - y * w),
           0,
           2 * (x * y - z * w),
           1 - 2 * (x * x + z * z),
           2 * (y * z + x * w),
           0,
           2 * (x * z + y * w),
           2 * (y * z - x * w),
           1 - 2 * (x * x + y * y),
           0,
           t[0],
           t[1],
           t[2],
           1};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c * 4 + r] *= s[c];
  return m;
}

inline std::array<double, 3> apply(const Mat& m, const std::array<double, 3>& p) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i];
  return r;
}

// Appendix C: slerp along the shorter arc.
inline Vec slerp(Vec a, Vec b, double t) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    for (double& v : b) v = -v;
    d = -d;
  }
  Vec r(4);
  if (d > 0.9995) {
    double len = 0;
    for (int i = 0; i < 4; ++i) len += (r[i] = a[i] + t * (b[i] - a[i])) * r[i];
    for (double& v : r) v /= std::sqrt(len);
    return r;
  }
  const double a0 = std::acos(d), s = std::sin(a0);
  for (int i = 0; i < 4; ++i) r[i] = (std::sin((1 - t) * a0) * a[i] + std::sin(t * a0) * b[i]) / s;
  return r;
}

// One sampler evaluated at time tc with the spec's rules (clamped outside the keys).
inline Vec sample(const std::vector<double>& times, const std::vector<double>& out, int width,
                  const std::string& interp, double tc, bool rotation) {
  const bool cubic = interp == "CUBICSPLINE";
  const size_t n = times.size();
  auto value = [&](size_t k) {
    const size_t off = (cubic ? 3 * k + 1 : k) * size_t(width);
    return Vec(out.begin() + long(off), out.begin() + long(off) + width);
  };
  if (tc <= times[0]) return value(0);
  if (tc >= times[n - 1]) return value(n - 1);
  size_t k = 0;
  while (!(times[k] <= tc && tc < times[k + 1])) ++k;
  const double td = times[k + 1] - times[k], t = (tc - times[k]) / td;
  if (interp == "STEP") return value(k);
  Vec a = value(k), b = value(k + 1), r = Vec(size_t(width));
  if (!cubic) {
    if (rotation) return slerp(a, b, t);
    for (int i = 0; i < width; ++i) r[i] = a[i] + t * (b[i] - a[i]);
    return r;
  }
  // p(t) = (2t^3 - 3t^2 + 1) v_k + td (t^3 - 2t^2 + t) b_k + (-2t^3 + 3t^2) v_k+1 + td (t^3 - t^2) a_k+1
  const double* bk = out.data() + (3 * k + 2) * size_t(width);     // out-tangent of k
  const double* ak1 = out.data() + (3 * (k + 1)) * size_t(width);  // in-tangent of k+1
  const double t2 = t * t, t3 = t2 * t;
  for (int i = 0; i < width; ++i)
    r[i] = (2 * t3 - 3 * t2 + 1) * a[i] + td * (t3 - 2 * t2 + t) * bk[i] + (-2 * t3 + 3 * t2) * b[i] +
           td * (t3 - t2) * ak1[i];
  if (rotation) {
    double len = 0;
    for (double v : r) len += v * v;
    for (double& v : r) v /= std::sqrt(len);
  }
  return r;
}

// Local matrix of node `ni` at time tc: its matrix, or T*R*S with animated parts from any channel.
inline Mat local(const File& f, int ni, double tc) {
  const json& n = f.j["nodes"][ni];
  if (n.contains("matrix")) {
    Mat m;
    for (int i = 0; i < 16; ++i) m[i] = n["matrix"][i];
    return m;
  }
  Vec t = n.value("translation", Vec{0, 0, 0}), r = n.value("rotation", Vec{0, 0, 0, 1}),
      s = n.value("scale", Vec{1, 1, 1});
  bool done[3] = {false, false, false};
  for (const auto& anim : f.j.value("animations", json::array()))
    for (const auto& ch : anim["channels"]) {
      if (ch["target"].value("node", -1) != ni) continue;
      const std::string path = ch["target"]["path"];
      const json& smp = anim["samplers"][ch["sampler"].get<int>()];
      const auto times = f.accessor(smp["input"]);
      const auto out = f.accessor(smp["output"]);
      const std::string interp = smp.value("interpolation", "LINEAR");
      if (path == "translation" && !done[0]) t = sample(times, out, 3, interp, tc, false), done[0] = true;
      if (path == "rotation" && !done[1]) r = sample(times, out, 4, interp, tc, true), done[1] = true;
      if (path == "scale" && !done[2]) s = sample(times, out, 3, interp, tc, false), done[2] = true;
    }
  return trs(t, r, s);
}

inline int parent_of(const File& f, int ni) {
  const auto& nodes = f.j["nodes"];
  for (size_t p = 0; p < nodes.size(); ++p)
    for (const auto& c : nodes[p].value("children", json::array()))
      if (c.get<int>() == ni) return int(p);
  return -1;
}

inline Mat world(const File& f, int ni, double tc) {
  Mat m = local(f, ni, tc);
  for (int p = parent_of(f, ni); p >= 0; p = parent_of(f, p)) m = mul(local(f, p, tc), m);
  return m;
}

}  // namespace gltf_mini
