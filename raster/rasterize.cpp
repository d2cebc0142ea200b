// Must equal raster/reference.cpp (tests/test_raster_reference.cpp); speed: docs/performance.md
//
// rasterize.cpp: stages 8 and 9 for one triangle within one tile, the pixels of reference.cpp's
// loop (fragment_at, the depth test) visited 8 at a time.
#include "raster/rasterize.h"

#include <algorithm>

namespace rayster::raster {

namespace {

// The fill rule as a branch-free mask: e > 0, or e == 0 on an edge that owns its ties.
inline bool inside(double e, bool owns_ties) {
  return (e > 0.0) | ((e == 0.0) & owns_ties);
}

// What every pixel of a triangle within a tile shares: the planes' steps one pixel right, the
// fill rule's owners of ties, the tile's first image column, the bounding box's columns (in
// tile coordinates) and the triangle's id.
struct TriangleInTile {
  double dedx0, dedx1, dedx2, dzdx;
  bool owns0, owns1, owns2;
  int tile_x0, first_col, last_col;
  std::int32_t id;
};
// One image row's edge values and z at image column 0 (row_at).
struct Row {
  double e0, e1, e2, z;
};

// One pixel, column col of the tile's row: covered (the fill rule, and inside the bounding
// box), its z, the depth test, and the winner: the same arithmetic as plane_at_pixel. No
// branches (masks and blends), so that 8 pixels run as one vector.
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void test_fragment(const TriangleInTile& s, const Row& r, int col,
                                                 float& depth, std::int32_t& winner,
                                                 std::uint16_t& coverage) {
  const double x = s.tile_x0 + col;
  const bool covered = inside(r.e0 + x * s.dedx0, s.owns0) & inside(r.e1 + x * s.dedx1, s.owns1) &
                       inside(r.e2 + x * s.dedx2, s.owns2) & (col >= s.first_col) &
                       (col <= s.last_col);
  const float z = float(r.z + x * s.dzdx);
  bool pass = covered;
  if constexpr (kDepthTest) {
    pass = covered & depth_test_passes(z, depth);
    depth = pass ? z : depth;
  }
  winner = pass ? s.id : winner;
  if constexpr (kCount) coverage = std::uint16_t(coverage + (covered ? 1 : 0));
}

// The inner loop's unit: 8 neighbouring pixels of a row.
constexpr int kPixelBlock = 8;

// The kPixelBlock pixels of a row from column col0 on. (The pointers, at column col0 of the row:
// parameters, so that __restrict holds.)
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void pixel_block(const TriangleInTile& s, const Row& r, int col0,
                                               float* __restrict depth,
                                               std::int32_t* __restrict winner,
                                               std::uint16_t* __restrict coverage) {
  for (int j = 0; j < kPixelBlock; ++j) {
    test_fragment<kDepthTest, kCount>(s, r, col0 + j, depth[j], winner[j], coverage[j]);
  }
}

// Image row y's values at column 0 (the same row_at as the reference loop).
inline Row row_values(const PixelPlanes& p, int y) {
  return {row_at(p.e[0], p.dedy[0], y), row_at(p.e[1], p.dedy[1], y), row_at(p.e[2], p.dedy[2], y),
          row_at(p.z, p.dzdy, y)};
}

// reference.cpp's "for every pixel in A" over the rows ly0..ly1 and columns lx0..lx1 of the
// tile (the triangle's box within it): the same edge values and z as plane_at_pixel.
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void rasterize_rows(const PixelPlanes& p, int lx0, int lx1, int ly0,
                                                  int ly1, std::int32_t id, TileState& st) {
  const TriangleInTile s{
      p.dedx[0],  p.dedx[1], p.dedx[2], p.dzdx, p.owns_ties[0], p.owns_ties[1], p.owns_ties[2],
      st.tile.x0, lx0,       lx1,       id};
  const auto at = [](int ly, int lx) { return ly * TileState::kSide + lx; };
  const int ty0 = st.tile.y0;
  if (lx1 - lx0 < kPixelBlock) {
    // A narrow triangle (most of a dense mesh's): one block per row, the same columns in every
    // row (from lx0, moved left where they would pass the tile's right edge).
    const int col0 = std::min(lx0, TileState::kSide - kPixelBlock);
    for (int ly = ly0; ly <= ly1; ++ly) {
      const int i = at(ly, col0);
      pixel_block<kDepthTest, kCount>(s, row_values(p, ty0 + ly), col0, st.depth + i, st.winner + i,
                                      st.coverage + i);
    }
    return;
  }
  // Whole blocks, aligned to the tile.
  const int begin = lx0 & ~(kPixelBlock - 1), end = (lx1 + kPixelBlock) & ~(kPixelBlock - 1);
  for (int ly = ly0; ly <= ly1; ++ly) {
    const Row r = row_values(p, ty0 + ly);
    float* __restrict depth = st.depth + at(ly, 0);
    std::int32_t* __restrict winner = st.winner + at(ly, 0);
    std::uint16_t* __restrict coverage = st.coverage + at(ly, 0);

    // Each edge value is monotonic along the row, so its values at the span's two ends bound
    // it: a row strictly outside one edge at both ends has no fragment; a row strictly inside
    // all three at both ends is covered throughout, and only the depth test is left to do.
    const double x0 = s.tile_x0 + lx0, x1 = s.tile_x0 + lx1;
    const double e00 = r.e0 + x0 * s.dedx0, e01 = r.e0 + x1 * s.dedx0;
    const double e10 = r.e1 + x0 * s.dedx1, e11 = r.e1 + x1 * s.dedx1;
    const double e20 = r.e2 + x0 * s.dedx2, e21 = r.e2 + x1 * s.dedx2;
    if ((e00 < 0.0 && e01 < 0.0) || (e10 < 0.0 && e11 < 0.0) || (e20 < 0.0 && e21 < 0.0)) continue;
    const bool full =
        (e00 > 0.0) & (e01 > 0.0) & (e10 > 0.0) & (e11 > 0.0) & (e20 > 0.0) & (e21 > 0.0);
    if (full && !kCount) {
      for (int lx = lx0; lx <= lx1; ++lx) {
        const float z = float(r.z + double(s.tile_x0 + lx) * s.dzdx);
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
      test_fragment<kDepthTest, kCount>(s, r, lx, depth[lx], winner[lx], coverage[lx]);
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
  const PixelPlanes p = pixel_planes(s);
  const int lx0 = x0 - t.x0, lx1 = x1 - t.x0, ly0 = y0 - t.y0, ly1 = y1 - t.y0;
  if (options.depth_test) {
    if (options.count_coverage)
      rasterize_rows<true, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      rasterize_rows<true, false>(p, lx0, lx1, ly0, ly1, id, st);
  } else {
    if (options.count_coverage)
      rasterize_rows<false, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      rasterize_rows<false, false>(p, lx0, lx1, ly0, ly1, id, st);
  }
}

FragmentProbe probe_fragment(const TriangleSetup& s, int x, int y) {
  FragmentProbe p;
  if (s.degenerate) return p;
  const PixelPlanes planes = pixel_planes(s);
  p.covered = p.in_bounds = s.bounds.contains(x, y);
  for (int k = 0; k < 3; ++k) {
    p.e[k] = plane_at_pixel(planes.e[k], planes.dedx[k], planes.dedy[k], x, y);
    p.inside_edge[k] = inside(p.e[k], planes.owns_ties[k]);
    p.covered = p.covered && p.inside_edge[k];
  }
  p.z = plane_at_pixel(planes.z, planes.dzdx, planes.dzdy, x, y);
  p.depth = float(p.z);
  return p;
}

}  // namespace rayster::raster
