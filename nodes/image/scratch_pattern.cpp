#include "image/scratch_pattern.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "image/box_filter.h"
#include "image/buffer.h"
#include "image/noise.h"
#include "image/over.h"
#include "image/parallel.h"
#include "image/scratch_surface.h"
#include "image/srgb.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

constexpr int kBandRows = 32;
constexpr uint32_t kNoStroke = std::numeric_limits<uint32_t>::max();

struct Pt {
  float x, y;        // pixel space (x right, y down), not wrapped
  float hw;          // half width here, pixels
  bool gap = false;  // the previous point is in another UV island: no line from it
};

struct Stroke {
  float depth = 0, bright = 0, wear = 1;
  size_t p0 = 0, p1 = 0;   // points [p0, p1)
  int ymin = 1, ymax = 0;  // rows touched, not wrapped
};

inline int wrap(int i, int n) {
  const int m = i % n;
  return m < 0 ? m + n : m;
}

// Direction map lookup (smoothed map, UV-space axial vector), in image space; false if no data there.
bool direction_at(const ImageBuffer& d, double x, double y, int W, int H, float& ox, float& oy) {
  const int dx = wrap(int(std::floor(x / W * d.width)), d.width);
  const int dy = wrap(int(std::floor(y / H * d.height)), d.height);
  const float c = d.at(dx, dy, 0), s = d.at(dx, dy, 1);
  if (!(c * c + s * s > 1e-12f)) return false;
  const float phi = 0.5f * std::atan2(s, c);  // UV space, V up
  ox = std::cos(phi);
  oy = -std::sin(phi);  // image rows run down
  return true;
}

// The integral of the groove's cross-section (1 at the centre line, 0 at hw) from the centre line to a
// signed distance x, pixels.
float profile_integral(ScratchProfile p, float hw, float x) {
  const float ax = std::min(std::abs(x), hw);
  float g = 0.f;
  switch (p) {
    case ScratchProfile::V:
      g = ax - ax * ax / (2.f * hw);
      break;
    case ScratchProfile::U: {
      const float u = ax / hw;
      g = 0.5f * hw * (u * std::sqrt(std::max(0.f, 1.f - u * u)) + std::asin(u));
      break;
    }
    case ScratchProfile::Flat:
      g = ax;
      break;
  }
  return x < 0 ? -g : g;
}

// One pass of a grey-level max (dilate) or min (erode) over 2r + 1 texels along x or y, wrapping.
ImageBuffer extreme_pass(const ImageBuffer& in, int r, bool along_x, bool take_max, int threads) {
  ImageBuffer out(in.width, in.height, 1);
  parallel_ranges(0, in.height, threads, 16, [&](int64_t y0, int64_t y1) {
    for (int y = int(y0); y < int(y1); ++y)
      for (int x = 0; x < in.width; ++x) {
        float v = in.at(x, y);
        for (int k = -r; k <= r; ++k) {
          const float o = along_x ? in.at(wrap(x + k, in.width), y) : in.at(x, wrap(y + k, in.height));
          v = take_max ? std::max(v, o) : std::min(v, o);
        }
        out.at(x, y) = v;
      }
  });
  return out;
}

// The mask's wear in [0, 1] per texel (0 where it is empty), with holes narrower than about 0.002 UV
// closed (a grey-level closing: dilate, then erode). Contacts sampled a fixed world distance apart leave
// gaps a few texels wide at a fine resolution and none at a coarse one; read raw, they would end strokes
// and block starts more often the finer the map. The closing keeps the track's outer edge.
ImageBuffer wear_values(const WearMask& m, int threads) {
  const ImageBuffer& b = *m.image;
  ImageBuffer w(b.width, b.height, 1);
  for (size_t i = 0; i < w.pixels.size(); ++i)
    w.pixels[i] =
        std::min(1.f, scratch_alpha(b.pixels.data() + i * size_t(b.channels), b.channels, m.is_color, 0.f));
  const int r = std::max(1, int(std::lround(0.001 * std::max(b.width, b.height))));
  w = extreme_pass(extreme_pass(w, r, true, true, threads), r, false, true, threads);
  return extreme_pass(extreme_pass(w, r, true, false, threads), r, false, false, threads);
}

// A 1-channel map's value at pixel (x, y) of a W x H pattern (nearest texel, wrapped).
float map_at(const ImageBuffer& b, double x, double y, int W, int H) {
  const int mx = wrap(int(std::floor(x / W * b.width)), b.width);
  const int my = wrap(int(std::floor(y / H * b.height)), b.height);
  return b.pixels[(size_t(my) * size_t(b.width) + size_t(mx)) * size_t(b.channels)];
}

struct Layout {
  std::vector<Stroke> strokes;
  std::vector<Pt> pts;
};

Layout layout_strokes(const ScratchParams& p, const ImageBuffer* direction, const WearMask& mask,
                      int threads) {
  const int W = p.width, H = p.height;
  if (W <= 0 || H <= 0) throw std::invalid_argument("resolution must be positive");
  if (!(p.density >= 0) || !(p.length > 0) || !(p.width_uv > 0))
    throw std::invalid_argument("density must be >= 0, length and width > 0");
  if (direction && direction->channels < 2) throw std::invalid_argument("direction map needs 2 channels");
  if (mask.image && (mask.image->channels < 1 || mask.image->width <= 0 || mask.image->height <= 0))
    throw std::invalid_argument("wear mask is empty");
  for (const ImageBuffer* m : {p.world_per_uv, p.contact_depth})
    if (m && (m->channels < 1 || m->width <= 0 || m->height <= 0))
      throw std::invalid_argument("a world-scale or depth map is empty");
  // The raw direction map is per-texel and sparse; strokes follow its local average.
  ImageBuffer dir;
  if (direction) {
    const int r = std::max(1, int(std::lround(0.01 * std::max(direction->width, direction->height))));
    ImageBuffer two(direction->width, direction->height, 2);
    for (size_t i = 0; i < size_t(direction->width) * size_t(direction->height); ++i) {
      two.pixels[2 * i] = direction->pixels[i * size_t(direction->channels)];
      two.pixels[2 * i + 1] = direction->pixels[i * size_t(direction->channels) + 1];
    }
    dir = box_filter(two, r, Edge::Wrap, threads);
  }
  const bool follow = direction && p.follow > 0;
  const ImageBuffer wear = mask.image ? wear_values(mask, threads) : ImageBuffer();
  const double cos_turn = std::cos(std::clamp(p.max_turn, 0.0, 3.14159265358979));

  // Strokes, generated serially from per-stroke seeds: the same random numbers whatever is dropped.
  const double scale = 0.5 * (W + H);  // pixels per UV unit
  // World sizes: candidates at the UV density the most stretched chart needs (density x its scale^2), kept
  // with probability (local scale / that)^2, so every chart gets the same strokes per world area.
  const ScratchSurface* surf = p.surface;
  if (surf && (surf->width != W || surf->height != H))
    throw std::invalid_argument("the surface was made for another resolution");
  const ImageBuffer* world = surf ? nullptr : p.world_per_uv;
  double s_max = surf ? surf->max_world_per_uv : 0;
  if (world)
    for (size_t i = 0; i < world->pixels.size(); i += size_t(world->channels))
      if (std::isfinite(world->pixels[i])) s_max = std::max(s_max, double(world->pixels[i]));
  const bool sized = world || surf;
  const double candidates = sized ? p.density * s_max * s_max : p.density;
  if (!(candidates <= kMaxCandidateStrokes))
    throw std::invalid_argument("density " + std::to_string(p.density) + " needs " +
                                std::to_string(std::llround(candidates)) +
                                " candidate strokes (more than 8 million)" +
                                (sized ? ": it is per square scene unit with world-sized strokes" : ""));
  const size_t count = size_t(std::llround(candidates));
  Layout out;
  out.strokes.resize(count);
  std::vector<Pt>& pts = out.pts;
  for (size_t s = 0; s < count; ++s) {
    noise::Rng r(noise::hash(p.seed, int64_t(s)));
    double x = r.next() * W, y = r.next() * H;
    double len = p.length * r.range(0.4, 1.6) * scale;
    double hw = 0.5 * p.width_uv * r.range(0.5, 1.5) * scale;
    Stroke& st = out.strokes[s];
    st.depth = float(p.depth * r.range(0.4, 1.0));
    st.bright = float(r.range(0.55, 1.0));
    const double theta = p.angle + p.spread * (r.next() - 0.5);
    const double turn_draw = 2 * r.next() - 1;
    const double keep = r.next();
    const double keep_world = sized ? r.next() : 0.0;
    st.p0 = st.p1 = pts.size();
    st.ymin = 1, st.ymax = 0;  // no rows
    float w0 = 1.f;
    st.depth = float(std::min(1.0, st.depth * p.severity));
    if (!(std::min(1.0, p.severity) > keep)) continue;  // a hard surface scratches less often
    double s0 = 1;                                      // world length per UV length at the start
    SurfaceWalker walker;
    if (surf) {
      walker.tri = locate_triangle(*surf, {x, y});
      if (walker.tri < 0) continue;
      s0 = surf->triangles[size_t(walker.tri)].world_per_uv;
    } else if (world) {
      s0 = map_at(*world, x, y, W, H);
    }
    if (sized) {
      if (!(s0 > 0) || !((s0 / s_max) * (s0 / s_max) > keep_world)) continue;
      len /= s0;  // world units -> UV pixels here
      hw /= s0;
    }
    if (mask.image) {
      w0 = map_at(wear, x, y, W, H);
      if (!(double(w0) * std::min(1.0, p.severity) > keep)) continue;  // probability = the wear
      len *= 0.5 + 0.5 * w0;
    }
    // The groove's depth and width follow the contact depth when there is one, else the wear.
    const bool shaped = p.contact_depth || mask.image;
    const double d0 =
        p.contact_depth ? std::clamp(double(map_at(*p.contact_depth, x, y, W, H)), 0.0, 1.0) : double(w0);
    if (shaped) {
      st.depth *= float(0.35 + 0.65 * d0);
      hw *= 0.6 + 0.4 * d0;
    }
    st.wear = w0;
    double hx = std::cos(theta), hy = -std::sin(theta);
    double sx = hx, sy = hy;                            // the heading at the start
    const double turn = p.curvature * turn_draw / len;  // radians per pixel
    const int steps = std::max(2, int(std::ceil(len)));
    const double step = len / steps;
    // World-sized: each step covers the same world length, in as many pixels as the local scale gives.
    const double step_world = step * s0;
    double ymin = y, ymax = y;
    // On a surface the half width follows the island the point is on (hw is the start island's).
    const double hw_world = hw * s0;
    auto push = [&](double px, double py, int32_t tri, bool gap) {
      const double here = tri >= 0 ? hw_world / surf->triangles[size_t(tri)].world_per_uv : hw;
      pts.push_back({float(px), float(py), float(here), gap});
      ymin = std::min(ymin, py);
      ymax = std::max(ymax, py);
    };
    std::vector<SeamCrossing> seams;
    for (int i = 0; i <= steps; ++i) {
      if (i > 0 && mask.image && !(map_at(wear, x, y, W, H) > 0.f)) break;  // the contact track ends
      double step_here = step;
      if (world && i > 0) {
        const double si = map_at(*world, x, y, W, H);
        if (!(si > 0)) break;  // off the charts
        step_here = step_world / si;
      }
      push(x, y, walker.tri, false);
      float dx, dy;
      if (follow && direction_at(dir, x, y, W, H, dx, dy)) {
        if (dx * hx + dy * hy < 0) {
          dx = -dx;
          dy = -dy;
        }
        // A map that has turned far from the stroke's start is the motion reversing or turning a corner
        // (the end of a drawer's travel): a real scratch ends there rather than hook.
        if (i > 0 && p.follow >= 1 && double(dx) * sx + double(dy) * sy < cos_turn) break;
        const double nx = hx + p.follow * (dx - hx), ny = hy + p.follow * (dy - hy);
        const double n = std::hypot(nx, ny);
        if (n > 1e-6) {
          hx = nx / n;
          hy = ny / n;
        }
      }
      if (i == 0) sx = hx, sy = hy;
      const double c = std::cos(turn * step), sn = std::sin(turn * step);
      const double rx = hx * c - hy * sn, ry = hx * sn + hy * c;
      hx = rx;
      hy = ry;
      if (!surf) {
        x += hx * step_here;
        y += hy * step_here;
        continue;
      }
      // On the surface: the step's world length, across triangle edges; at a seam the stroke leaves this
      // island at the edge and goes on from the same point of the edge in the neighbouring one.
      if (i == steps) break;
      walker.px = {x, y};
      walker.heading = {hx, hy};
      walker.carried = {sx, sy};
      seams.clear();
      const bool on = walk_surface(*surf, walker, step_world / scale, seams);
      for (const SeamCrossing& c : seams) {
        push(c.exit.x, c.exit.y, c.exit_tri, false);
        push(c.entry.x, c.entry.y, c.entry_tri, true);
      }
      if (!on) break;  // a border of the surface
      x = walker.px.x, y = walker.px.y;
      hx = walker.heading.x, hy = walker.heading.y;
      sx = walker.carried.x, sy = walker.carried.y;
    }
    const size_t n = pts.size() - st.p0;
    if (n < 2) {
      pts.resize(st.p0);
      continue;
    }
    // Tapered ends over the stroke's actual length (it may have ended early).
    for (size_t k = 0; k < n; ++k) {
      const double t = double(k) / double(n - 1);
      const double taper = std::sqrt(std::max(0.0, std::sin(3.14159265358979 * t)));
      pts[st.p0 + k].hw *= float(std::max(0.15, taper));
    }
    st.p1 = pts.size();
    st.ymin = int(std::floor(ymin - hw - 2));
    st.ymax = int(std::ceil(ymax + hw + 2));
  }
  return out;
}

}  // namespace

std::vector<StrokePath> scratch_stroke_paths(const ScratchParams& p, const ImageBuffer* direction,
                                             WearMask mask, int threads) {
  const Layout l = layout_strokes(p, direction, mask, threads);
  std::vector<StrokePath> out;
  for (const Stroke& st : l.strokes) {
    if (st.p1 - st.p0 < 2) continue;
    StrokePath path;
    path.wear = st.wear;
    for (size_t k = st.p0; k < st.p1; ++k) {
      if (l.pts[k].gap) path.gaps.push_back(k - st.p0);
      path.points.push_back({l.pts[k].x, l.pts[k].y});
    }
    out.push_back(std::move(path));
  }
  return out;
}

ScratchImages scratch_pattern(const ScratchParams& p, const ImageBuffer* direction, int threads,
                              WearMask mask) {
  const int W = p.width, H = p.height;
  const Layout layout = layout_strokes(p, direction, mask, threads);
  const std::vector<Stroke>& strokes = layout.strokes;
  const std::vector<Pt>& pts = layout.pts;
  const size_t count = strokes.size();

  // Strokes per band of wrapped rows.
  const int nbands = (H + kBandRows - 1) / kBandRows;
  std::vector<std::vector<uint32_t>> band_strokes(static_cast<size_t>(nbands));
  for (size_t s = 0; s < count; ++s) {
    const Stroke& st = strokes[s];
    std::vector<uint8_t> hit(static_cast<size_t>(nbands), 0);
    if (st.p1 - st.p0 < 2) continue;
    if (st.ymax - st.ymin + 1 >= H)
      std::fill(hit.begin(), hit.end(), 1);
    else
      for (int y = st.ymin; y <= st.ymax; ++y) hit[size_t(wrap(y, H) / kBandRows)] = 1;
    for (int b = 0; b < nbands; ++b)
      if (hit[size_t(b)]) band_strokes[size_t(b)].push_back(uint32_t(s));
  }

  ScratchImages out{make_buffer(W, H, 4), make_buffer(W, H, 1)};
  std::array<float, 3> idle;  // colour under alpha 0, so filtering never pulls in black
  for (int c = 0; c < 3; ++c) idle[size_t(c)] = srgb_to_linear(p.metal[size_t(c)] * 0.7f);
  parallel_ranges(0, nbands, threads, 1, [&](int64_t b0, int64_t b1) {
    for (int64_t b = b0; b < b1; ++b) {
      const int y0 = int(b) * kBandRows, y1 = std::min(H, y0 + kBandRows);
      const size_t n = size_t(y1 - y0) * size_t(W);
      std::vector<float> cov(n, 0.f), prof(n, 0.f), hgt(n, 1.f);
      std::vector<uint32_t> id(n, kNoStroke);
      for (uint32_t s : band_strokes[size_t(b)]) {
        const Stroke& st = strokes[s];
        for (size_t k = st.p0; k + 1 < st.p1; ++k) {
          const Pt a = pts[k], e = pts[k + 1];
          if (e.gap) continue;
          const float hw = 0.5f * (a.hw + e.hw);
          const float pad = hw + 1.5f;
          const int ya = int(std::floor(std::min(a.y, e.y) - pad)),
                    yb = int(std::ceil(std::max(a.y, e.y) + pad));
          const int xa = int(std::floor(std::min(a.x, e.x) - pad)),
                    xb = int(std::ceil(std::max(a.x, e.x) + pad));
          const float sx = e.x - a.x, sy = e.y - a.y, sl2 = sx * sx + sy * sy;
          for (int yy = ya; yy <= yb; ++yy) {
            const int wy = wrap(yy, H);
            if (wy < y0 || wy >= y1) continue;
            for (int xx = xa; xx <= xb; ++xx) {
              const float cx = float(xx) + 0.5f - a.x, cy = float(yy) + 0.5f - a.y;
              const float t = sl2 > 0 ? std::clamp((cx * sx + cy * sy) / sl2, 0.f, 1.f) : 0.f;
              const float dx = cx - t * sx, dy = cy - t * sy;
              const float dist = std::sqrt(dx * dx + dy * dy);
              // Coverage and groove are averaged across the texel's width (the stroke's true width in
              // the texel, whatever the resolution): a 4096 map averaged down to 1024 gives the 1024 one.
              const float c = std::max(0.f, std::min(dist + 0.5f, hw) - std::max(dist - 0.5f, -hw));
              if (c <= 0.f) continue;
              const size_t i = size_t(wy - y0) * size_t(W) + size_t(wrap(xx, W));
              const float groove =
                  profile_integral(p.profile, hw, dist + 0.5f) - profile_integral(p.profile, hw, dist - 0.5f);
              if (!(1.f - groove < 1.f)) continue;  // a sliver too thin to mark the height: not drawn
              hgt[i] = std::min(hgt[i], 1.f - st.depth * groove);
              const float pr = std::min(1.f, groove / c);  // the cross-section's mean over the covered part
              if (c > cov[i] || (c == cov[i] && s < id[i])) {
                cov[i] = c;
                id[i] = s;
                prof[i] = pr;
              }
            }
          }
        }
      }
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < W; ++x) {
          const size_t i = size_t(y - y0) * size_t(W) + size_t(x);
          float* o = &out.color.at(x, y, 0);
          out.height.at(x, y) = hgt[i];
          if (id[i] == kNoStroke) {
            o[0] = idle[0];
            o[1] = idle[1];
            o[2] = idle[2];
            o[3] = 0.f;
            continue;
          }
          const float grain = 1.f + 0.08f * (noise::unit(noise::lattice(uint32_t(p.seed), x, y)) - 0.5f);
          const float k = strokes[id[i]].bright * (0.7f + 0.3f * prof[i]) * grain;
          for (int c = 0; c < 3; ++c) o[c] = srgb_to_linear(std::min(1.f, p.metal[size_t(c)] * k));
          o[3] = cov[i];
        }
    }
  });
  return out;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
