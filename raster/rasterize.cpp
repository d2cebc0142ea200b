#include "raster/rasterize.h"

#include <algorithm>

namespace rayster::raster {

namespace {

// The planes' values at the tile's reference corner, (x_tile + 0.5, y_tile + 0.5), and the
// steps. Not inlined: the corner is computed by this one piece of code for the render (whose
// kernel is compiled several times, for AVX-512, AVX2 and baseline) and for probe_fragment,
// so that no compiler contraction (a fused multiply-add in one copy and not in another) can
// make --explain see a different number than the render did.
struct CornerValues {
  std::array<double, 3> e, a, b;  // edge values at the corner, d/dx, d/dy (exact: float differences)
  std::array<bool, 3> ties;       // fill-rule owners
  double z, zdx, zdy;             // z at the corner; its steps rounded to float precision
};

[[gnu::noinline]] CornerValues corner_values(const TriangleSetup& s, const Tile& tile) {
  CornerValues c;
  const double cx = tile.x0 + kPixelCenter, cy = tile.y0 + kPixelCenter;
  for (int k = 0; k < 3; ++k) {
    c.e[k] = s.edge[k].at(cx, cy);
    c.a[k] = s.edge[k].a;
    c.b[k] = s.edge[k].b;
    c.ties[k] = s.edge[k].owns_ties;
  }
  c.z = s.at(s.z, cx, cy);
  // With 24-bit steps, (small integer) * step is exact in double, so every z below is one
  // rounding of an exact sum, whichever instructions compute it. The change to the plane is
  // below float resolution over a 128-pixel tile.
  c.zdx = double(float(s.z.dx));
  c.zdy = double(float(s.z.dy));
  return c;
}

// Every value the inner loop computes is "row value + small integer * exact step": one
// rounding, the same with or without fused multiply-add.
inline double step(double row, double d, double slope) { return row + d * slope; }

// e > 0, or e == 0 on an edge that owns its ties: the fill rule as a branch-free mask.
inline bool inside(double e, bool owns_ties) { return (e > 0.0) | ((e == 0.0) & owns_ties); }

// Spans shorter than this take the scalar path (a vector block would be mostly masked off).
constexpr int kShortSpan = 4;

// lecture 04: compute depth z of A at (i, j), and the test, for every pixel in A
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void kernel(const CornerValues& c, int lx0, int lx1, int ly0,
                                          int ly1, std::int32_t id, TileState& st) {
  const double a0 = c.a[0], a1 = c.a[1], a2 = c.a[2], zdx = c.zdx;
  const bool t0 = c.ties[0], t1 = c.ties[1], t2 = c.ties[2];
  // Whole blocks of 8 pixels (aligned to the tile): a fixed vector shape for the compiler.
  const int begin = lx0 & ~7, end = (lx1 + 8) & ~7;
  for (int ly = ly0; ly <= ly1; ++ly) {
    const double dy = ly;  // one row down: + dE/dy, as an exact multiple
    const double r0 = step(c.e[0], dy, c.b[0]);
    const double r1 = step(c.e[1], dy, c.b[1]);
    const double r2 = step(c.e[2], dy, c.b[2]);
    // lecture 05: z computed incrementally (one row down: + dz/dy; one pixel right: + dz/dx)
    const double rz = step(c.z, dy, c.zdy);
    float* __restrict depth = st.depth + ly * TileState::kSide;
    std::int32_t* __restrict winner = st.winner + ly * TileState::kSide;
    std::uint16_t* __restrict coverage = st.coverage + ly * TileState::kSide;

    // Each edge value is monotonic along the row (an exact step, then one rounding), so its
    // values at the span's two ends bound it: a row strictly outside one edge at both ends has
    // no fragment; a row strictly inside all three at both ends is covered throughout, and
    // only the depth test is left to do.
    const double d0 = lx0, d1 = lx1;
    const double e00 = step(r0, d0, a0), e01 = step(r0, d1, a0);
    const double e10 = step(r1, d0, a1), e11 = step(r1, d1, a1);
    const double e20 = step(r2, d0, a2), e21 = step(r2, d1, a2);
    if ((e00 < 0.0 && e01 < 0.0) || (e10 < 0.0 && e11 < 0.0) || (e20 < 0.0 && e21 < 0.0)) continue;
    const bool full = (e00 > 0.0) & (e01 > 0.0) & (e10 > 0.0) & (e11 > 0.0) & (e20 > 0.0) & (e21 > 0.0);
    if (full && !kCount) {
      for (int lx = lx0; lx <= lx1; ++lx) {
        const float z = float(step(rz, double(lx), zdx));
        bool pass = true;
        if constexpr (kDepthTest) {
          pass = depth_test_passes(z, depth[lx]);
          depth[lx] = pass ? z : depth[lx];
        }
        winner[lx] = pass ? id : winner[lx];
      }
      continue;
    }
    // A short span (small triangles): just its pixels, with the same arithmetic, still
    // without branches (whether a pixel is covered is data, not control flow).
    if (lx1 - lx0 < kShortSpan) {
      for (int lx = lx0; lx <= lx1; ++lx) {
        const double dx = lx;
        const bool covered =
            inside(step(r0, dx, a0), t0) & inside(step(r1, dx, a1), t1) & inside(step(r2, dx, a2), t2);
        const float z = float(step(rz, dx, zdx));
        bool pass = covered;
        if constexpr (kDepthTest) {
          pass = covered & depth_test_passes(z, depth[lx]);
          depth[lx] = pass ? z : depth[lx];
        }
        winner[lx] = pass ? id : winner[lx];
        if constexpr (kCount) coverage[lx] = std::uint16_t(coverage[lx] + (covered ? 1 : 0));
      }
      continue;
    }
    // The vectorized loop: structure of arrays, no branches (masks and blends).
    for (int lx = begin; lx < end; ++lx) {
      const double dx = lx;  // one pixel right: + dE/dx, as an exact multiple
      const bool covered = inside(step(r0, dx, a0), t0) & inside(step(r1, dx, a1), t1) &
                           inside(step(r2, dx, a2), t2) & (lx >= lx0) & (lx <= lx1);
      const float z = float(step(rz, dx, zdx));
      bool pass = covered;
      if constexpr (kDepthTest) {
        pass = covered & depth_test_passes(z, depth[lx]);
        depth[lx] = pass ? z : depth[lx];
      }
      winner[lx] = pass ? id : winner[lx];
      if constexpr (kCount) coverage[lx] = std::uint16_t(coverage[lx] + (covered ? 1 : 0));
    }
  }
}

}  // namespace

[[gnu::target_clones("avx512f", "avx2", "default")]]
void rasterize_in_tile(const TriangleSetup& s, std::int32_t id, TileState& st,
                       const RasterOptions& options) {
  if (s.degenerate) return;
  const Tile& t = st.tile;
  const int x0 = std::max(s.bounds.x0, t.x0), x1 = std::min(s.bounds.x1, t.x1 - 1);
  const int y0 = std::max(s.bounds.y0, t.y0), y1 = std::min(s.bounds.y1, t.y1 - 1);
  if (x0 > x1 || y0 > y1) return;
  const CornerValues c = corner_values(s, t);
  const int lx0 = x0 - t.x0, lx1 = x1 - t.x0, ly0 = y0 - t.y0, ly1 = y1 - t.y0;
  if (options.depth_test) {
    if (options.count_coverage)
      kernel<true, true>(c, lx0, lx1, ly0, ly1, id, st);
    else
      kernel<true, false>(c, lx0, lx1, ly0, ly1, id, st);
  } else {
    if (options.count_coverage)
      kernel<false, true>(c, lx0, lx1, ly0, ly1, id, st);
    else
      kernel<false, false>(c, lx0, lx1, ly0, ly1, id, st);
  }
}

FragmentProbe probe_fragment(const TriangleSetup& s, const Tile& tile, int x, int y) {
  FragmentProbe p;
  if (s.degenerate) return p;
  const CornerValues c = corner_values(s, tile);
  const double dy = y - tile.y0, dx = x - tile.x0;
  p.covered = p.in_bounds = s.bounds.contains(x, y);
  for (int k = 0; k < 3; ++k) {
    p.e[k] = step(step(c.e[k], dy, c.b[k]), dx, c.a[k]);
    p.inside_edge[k] = inside(p.e[k], c.ties[k]);
    p.covered = p.covered && p.inside_edge[k];
  }
  p.z = step(step(c.z, dy, c.zdy), dx, c.zdx);
  p.depth = float(p.z);
  return p;
}

}  // namespace rayster::raster
