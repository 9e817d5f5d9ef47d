#pragma once
// closest_on_prepared for one point against eight triangles at once, branch-free: every Voronoi region's
// answer is computed in all lanes and the first region that holds (in closest_on_prepared's order)
// is selected per lane. Each lane performs the same float operations in the same order as
// closest_on_prepared, so its point, barycentrics and squared distance are the same bits; a texel's
// candidate scan can then take eight candidates per step and still find exactly the triangle the
// scalar scan finds. GCC vector extensions: two SSE registers on baseline x86-64, one AVX register in
// a function built for AVX2 (candidate_scan.cpp), NEON or scalar code elsewhere. Nothing here may be
// contracted into fused multiply-adds (the proximity library builds with -ffp-contract=off), or the
// lanes would round differently from closest_on_prepared. Slivers (closest point in double precision)
// are recomputed with closest_on_prepared by the caller: see TrianglePack::slivers.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "proximity/closest_point.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

// A function running closest_on_pack, built twice on x86-64: for AVX2 (chosen at load time where the
// processor has it) and for the baseline. Not under the sanitizers, whose run-time starts after the
// choice is made.
#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define TEXGRAPH_PACK_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define TEXGRAPH_PACK_CLONES
#endif

inline constexpr size_t kPackWidth = 8;
typedef float PackFloat __attribute__((vector_size(4 * kPackWidth)));
typedef int32_t PackMask __attribute__((vector_size(4 * kPackWidth)));

// Eight prepared triangles, one per lane, with the differences closest_on_prepared forms (b - a, c - a,
// c - b: the same float subtractions, done once). A lane without a triangle has NaN corners, so its
// squared distance is NaN and compares false with every limit.
struct alignas(32) TrianglePack {
  PackFloat ax, ay, az, bx, by, bz, cx, cy, cz;
  PackFloat abx, aby, abz, acx, acy, acz, bcx, bcy, bcz;
  PackFloat d00, d01, d11;
  uint32_t slivers = 0;  // bit i: lane i is a sliver, its answer comes from closest_on_prepared
};

// Every lane empty.
inline TrianglePack empty_pack() {
  const PackFloat n = PackFloat{} + std::numeric_limits<float>::quiet_NaN();
  return {n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, 0};
}

inline void set_lane(TrianglePack& p, size_t lane, const PreparedTriangle& t) {
  const glm::vec3 ab = t.b - t.a, ac = t.c - t.a, bc = t.c - t.b;
  p.ax[lane] = t.a.x, p.ay[lane] = t.a.y, p.az[lane] = t.a.z;
  p.bx[lane] = t.b.x, p.by[lane] = t.b.y, p.bz[lane] = t.b.z;
  p.cx[lane] = t.c.x, p.cy[lane] = t.c.y, p.cz[lane] = t.c.z;
  p.abx[lane] = ab.x, p.aby[lane] = ab.y, p.abz[lane] = ab.z;
  p.acx[lane] = ac.x, p.acy[lane] = ac.y, p.acz[lane] = ac.z;
  p.bcx[lane] = bc.x, p.bcy[lane] = bc.y, p.bcz[lane] = bc.z;
  p.d00[lane] = t.d00, p.d01[lane] = t.d01, p.d11[lane] = t.d11;
  if (t.sliver)
    p.slivers |= 1u << lane;
  else
    p.slivers &= ~(1u << lane);
}

// Per lane: closest point, its barycentric weights of b and c, and its squared distance to the query.
struct PackPoint {
  PackFloat x, y, z, b1, b2, distance2;
};

// closest_on_prepared(q, lane) for every lane (slivers excepted: their lanes hold the float
// kernel's answer, which closest_on_prepared does not give for them).
[[gnu::always_inline]] inline PackPoint closest_on_pack(const glm::vec3& q, const TrianglePack& t) {
  const PackFloat zero = PackFloat{}, one = zero + 1.f;
  const PackFloat apx = q.x - t.ax, apy = q.y - t.ay, apz = q.z - t.az;
  const PackFloat d1 = t.abx * apx + t.aby * apy + t.abz * apz;
  const PackFloat d2 = t.acx * apx + t.acy * apy + t.acz * apz;
  const PackFloat d3 = d1 - t.d00, d4 = d2 - t.d01;
  const PackFloat vc = d1 * d4 - d3 * d2;
  const PackFloat d5 = d1 - t.d01, d6 = d2 - t.d11;
  const PackFloat vb = d5 * d2 - d1 * d6;
  const PackFloat va = d3 * d6 - d5 * d4;
  // Face (the last region), then each earlier region overrides it where it holds, last to first.
  const PackFloat sum = va + vb + vc;
  PackFloat b1 = vb / sum, b2 = vc / sum;
  PackFloat x = t.ax + t.abx * b1 + t.acx * b2, y = t.ay + t.aby * b1 + t.acy * b2,
            z = t.az + t.abz * b1 + t.acz * b2;
  {  // edge bc
    const PackFloat e43 = d4 - d3, e56 = d5 - d6;
    const PackMask m = (va <= zero) & (e43 >= zero) & (e56 >= zero);
    const PackFloat w = e43 / (e43 + e56);
    x = m ? t.bx + w * t.bcx : x, y = m ? t.by + w * t.bcy : y, z = m ? t.bz + w * t.bcz : z;
    b1 = m ? one - w : b1, b2 = m ? w : b2;
  }
  {  // edge ac
    const PackMask m = (vb <= zero) & (d2 >= zero) & (d6 <= zero);
    const PackFloat w = d2 / (d2 - d6);
    x = m ? t.ax + w * t.acx : x, y = m ? t.ay + w * t.acy : y, z = m ? t.az + w * t.acz : z;
    b1 = m ? zero : b1, b2 = m ? w : b2;
  }
  {  // vertex c
    const PackMask m = (d6 >= zero) & (d5 <= d6);
    x = m ? t.cx : x, y = m ? t.cy : y, z = m ? t.cz : z;
    b1 = m ? zero : b1, b2 = m ? one : b2;
  }
  {  // edge ab
    const PackMask m = (vc <= zero) & (d1 >= zero) & (d3 <= zero);
    const PackFloat v = d1 / (d1 - d3);
    x = m ? t.ax + v * t.abx : x, y = m ? t.ay + v * t.aby : y, z = m ? t.az + v * t.abz : z;
    b1 = m ? v : b1, b2 = m ? zero : b2;
  }
  {  // vertex b
    const PackMask m = (d3 >= zero) & (d4 <= d3);
    x = m ? t.bx : x, y = m ? t.by : y, z = m ? t.bz : z;
    b1 = m ? one : b1, b2 = m ? zero : b2;
  }
  {  // vertex a
    const PackMask m = (d1 <= zero) & (d2 <= zero);
    x = m ? t.ax : x, y = m ? t.ay : y, z = m ? t.az : z;
    b1 = m ? zero : b1, b2 = m ? zero : b2;
  }
  const PackFloat dx = x - q.x, dy = y - q.y, dz = z - q.z;
  return {x, y, z, b1, b2, dx * dx + dy * dy + dz * dz};
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
