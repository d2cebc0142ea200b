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
  std::array<double, 3> e, a,
      b;                     // edge values at the corner, d/dx, d/dy (exact: float differences)
  std::array<bool, 3> ties;  // fill-rule owners
  double z, zdx, zdy;        // z at the corner; its steps rounded to float precision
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
inline double step(double row, double d, double slope) {
  return row + d * slope;
}

// e > 0, or e == 0 on an edge that owns its ties: the fill rule as a branch-free mask.
inline bool inside(double e, bool owns_ties) {
  return (e > 0.0) | ((e == 0.0) & owns_ties);
}

// What every pixel of a triangle within a tile uses: the planes' steps one pixel right, the
// fill rule's owners of ties, the bounding box's columns and the triangle's id.
struct Span {
  double a0, a1, a2, zdx;
  bool t0, t1, t2;
  int lx0, lx1;
  std::int32_t id;
};
// A row's edge values and z at its column 0.
struct Row {
  double e0, e1, e2, z;
};

// lecture 04: compute depth z of A at (i, j), and the test
// One pixel, column lx of the row: covered (the fill rule, and inside the bounding box), its
// z, the depth test, and the winner. No branches: whether a pixel is covered and whether it
// passes are data, not control flow, so the loops over pixels below vectorize (masks and
// blends).
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void fragment(const Span& s, const Row& r, int lx, float& depth,
                                            std::int32_t& winner, std::uint16_t& coverage) {
  const double dx = lx;  // one pixel right: + dE/dx, as an exact multiple
  const bool covered = inside(step(r.e0, dx, s.a0), s.t0) & inside(step(r.e1, dx, s.a1), s.t1) &
                       inside(step(r.e2, dx, s.a2), s.t2) & (lx >= s.lx0) & (lx <= s.lx1);
  const float z = float(step(r.z, dx, s.zdx));
  bool pass = covered;
  if constexpr (kDepthTest) {
    pass = covered & depth_test_passes(z, depth);
    depth = pass ? z : depth;
  }
  winner = pass ? s.id : winner;
  if constexpr (kCount) coverage = std::uint16_t(coverage + (covered ? 1 : 0));
}

// The inner loop's unit: a block of 8 pixels of a row, a fixed vector shape for the compiler
// (8 doubles: one AVX-512 register).
constexpr int kBlock = 8;

// The kBlock pixels of a row from column bx on. (The pointers, at column bx of the row, are
// parameters so that __restrict holds.)
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void block(const Span& s, const Row& r, int bx,
                                         float* __restrict depth, std::int32_t* __restrict winner,
                                         std::uint16_t* __restrict coverage) {
  for (int j = 0; j < kBlock; ++j) {
    fragment<kDepthTest, kCount>(s, r, bx + j, depth[j], winner[j], coverage[j]);
  }
}

// The row of tile row ly: the corner's values one step down per row, as exact multiples.
// lecture 05: z computed incrementally (one row down: + dz/dy; one pixel right: + dz/dx)
inline Row row_values(const CornerValues& c, int ly) {
  const double dy = ly;
  return {step(c.e[0], dy, c.b[0]), step(c.e[1], dy, c.b[1]), step(c.e[2], dy, c.b[2]),
          step(c.z, dy, c.zdy)};
}

// lecture 04: for every pixel in A
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void kernel(const CornerValues& c, int lx0, int lx1, int ly0, int ly1,
                                          std::int32_t id, TileState& st) {
  const Span s{c.a[0], c.a[1], c.a[2], c.zdx, c.ties[0], c.ties[1], c.ties[2], lx0, lx1, id};
  const auto at = [](int ly, int lx) { return ly * TileState::kSide + lx; };
  if (lx1 - lx0 < kBlock) {
    // A narrow triangle (most of a dense mesh's): one block per row, the same columns in every
    // row (from lx0, moved left where they would pass the tile's right edge), and no other
    // decision per row at all.
    const int bx = std::min(lx0, TileState::kSide - kBlock);
    for (int ly = ly0; ly <= ly1; ++ly) {
      const int i = at(ly, bx);
      block<kDepthTest, kCount>(s, row_values(c, ly), bx, st.depth + i, st.winner + i,
                                st.coverage + i);
    }
    return;
  }
  // Whole blocks, aligned to the tile.
  const int begin = lx0 & ~(kBlock - 1), end = (lx1 + kBlock) & ~(kBlock - 1);
  for (int ly = ly0; ly <= ly1; ++ly) {
    const Row r = row_values(c, ly);
    float* __restrict depth = st.depth + at(ly, 0);
    std::int32_t* __restrict winner = st.winner + at(ly, 0);
    std::uint16_t* __restrict coverage = st.coverage + at(ly, 0);

    // Each edge value is monotonic along the row (an exact step, then one rounding), so its
    // values at the span's two ends bound it: a row strictly outside one edge at both ends has
    // no fragment; a row strictly inside all three at both ends is covered throughout, and
    // only the depth test is left to do.
    const double d0 = lx0, d1 = lx1;
    const double e00 = step(r.e0, d0, s.a0), e01 = step(r.e0, d1, s.a0);
    const double e10 = step(r.e1, d0, s.a1), e11 = step(r.e1, d1, s.a1);
    const double e20 = step(r.e2, d0, s.a2), e21 = step(r.e2, d1, s.a2);
    if ((e00 < 0.0 && e01 < 0.0) || (e10 < 0.0 && e11 < 0.0) || (e20 < 0.0 && e21 < 0.0)) continue;
    const bool full =
        (e00 > 0.0) & (e01 > 0.0) & (e10 > 0.0) & (e11 > 0.0) & (e20 > 0.0) & (e21 > 0.0);
    if (full && !kCount) {
      for (int lx = lx0; lx <= lx1; ++lx) {
        const float z = float(step(r.z, double(lx), s.zdx));
        bool pass = true;
        if constexpr (kDepthTest) {
          pass = depth_test_passes(z, depth[lx]);
          depth[lx] = pass ? z : depth[lx];
        }
        winner[lx] = pass ? id : winner[lx];
      }
      continue;
    }
    for (int lx = begin; lx < end; ++lx) {
      fragment<kDepthTest, kCount>(s, r, lx, depth[lx], winner[lx], coverage[lx]);
    }
  }
}

}  // namespace

[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]] void rasterize_in_tile(
    const TriangleSetup& s, std::int32_t id, TileState& st, const RasterOptions& options) {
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
