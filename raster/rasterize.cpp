// Must equal raster/reference.cpp (tests/test_raster_reference.cpp); speed: docs/performance.md
//
// rasterize.cpp: stages 8 and 9 for one triangle within one tile, the pixels of reference.cpp's
// loop (fragment_at, the depth test): a narrow triangle 8 pixels a row, a wide one by the exact
// span of covered columns in each row.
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

// Where along a row a fragment lies inside one edge. Edge values are monotonic along a row
// (x * de/dx and its sum with the row's value round monotonically), and so is the fill rule's
// verdict on them: the columns inside one edge are a prefix or a suffix of the row, and the
// columns inside all three one interval. The guess (where e crosses 0, from a product) only
// says where to start: the loops step to the exact verdict's change, so the span is exact
// whatever the guess.
inline bool inside_at(double row_e, double dedx, bool owns, int x) {
  return inside(row_e + double(x) * dedx, owns);  // test_fragment's arithmetic
}
inline int clamp_guess(double g, int lo, int hi) {
  g = g > double(lo) ? g : double(lo);  // (a NaN guess becomes lo)
  g = g < double(hi) ? g : double(hi);
  return int(g);
}

// Narrows the tile columns [lo, hi] of a row to those inside one edge, whose value at image
// column 0 is row_e; false when none is left.
[[gnu::always_inline]] inline bool narrow_to_edge(double row_e, double dedx, bool owns,
                                                  double guess_step, int tile_x0, int& lo,
                                                  int& hi) {
  const auto in = [&](int col) { return inside_at(row_e, dedx, owns, tile_x0 + col); };
  const double crossing = row_e * guess_step - double(tile_x0);  // tile column where e = 0
  if (dedx > 0.0) {  // inside from some column on: the first one
    int c = clamp_guess(crossing + 1.0, lo, hi + 1);
    // Nearly always the guess: outside just before it, inside at it (one branch, taken the
    // same way row after row); otherwise step to the change.
    const bool before = (c > lo) & in(c - 1), at = (c > hi) | in(c);
    if (before | !at) [[unlikely]] {
      while (c > lo && in(c - 1)) --c;
      while (c <= hi && !in(c)) ++c;
    }
    lo = c;
  } else if (dedx < 0.0) {  // inside up to some column: the last one
    int c = clamp_guess(crossing, lo - 1, hi);
    const bool after = (c < hi) & in(c + 1), at = (c < lo) | in(c);
    if (after | !at) [[unlikely]] {
      while (c < hi && in(c + 1)) ++c;
      while (c >= lo && !in(c)) --c;
    }
    hi = c;
  } else if (!in(lo)) {  // the same verdict along the whole row
    return false;
  }
  return lo <= hi;
}

// Narrows the tile columns [lo, hi] of row r to the ones covered; false when none is.
[[gnu::always_inline]] inline bool covered_span(const TriangleInTile& s, const Row& r,
                                                const std::array<double, 3>& guess_step, int& lo,
                                                int& hi) {
  return narrow_to_edge(r.e0, s.dedx0, s.owns0, guess_step[0], s.tile_x0, lo, hi) &&
         narrow_to_edge(r.e1, s.dedx1, s.owns1, guess_step[1], s.tile_x0, lo, hi) &&
         narrow_to_edge(r.e2, s.dedx2, s.owns2, guess_step[2], s.tile_x0, lo, hi);
}

// The span search of kRowBlock rows at once (one row a lane): each edge's guess, checked
// with the exact verdicts on both sides of it. Where every check holds, the span is exact;
// a row where one does not goes to covered_span.
constexpr int kRowBlock = 8;

// Per edge: the guess's tile column, crossing = e * step + offset (where e = 0), and whether
// the edge bounds the span from the left (inside from the crossing on: de/dx > 0) or from the
// right. An edge along the rows (de/dx = 0) has the same verdict in the whole row; it is
// taken as a left bound whose guess is the first column, which its check confirms.
//
// A left bound's column is the first one inside, in [lx0, lx1 + 1]; a right bound's the last
// one, in [lx0 - 1, lx1]. Either is checked: outside just beyond it (unless it is the range's
// end: `end`), inside at it (unless it is past the range's other end, no column inside:
// `none`). The members are per edge and chosen once per triangle, so that the loop over the
// rows is straight-line code.
struct SpanGuess {
  std::array<double, 3> step{}, offset{};
  std::array<double, 3> round{};            // 1 for a left bound (the column after the crossing)
  std::array<int, 3> min{}, max{};          // the column's range
  std::array<int, 3> beyond{};              // -1 (left bound) or +1: the column just outside
  std::array<int, 3> end{}, none{};         // see above
  std::array<int, 3> lo_cap{}, hi_floor{};  // lo = max(lo, min(c, lo_cap)), hi likewise
};
inline SpanGuess span_guess(const PixelPlanes& p, int tile_x0, int lx0, int lx1) {
  constexpr int kLow = -(1 << 20), kHigh = 1 << 20;
  SpanGuess g;
  for (int k = 0; k < 3; ++k) {
    const double a = p.dedx[k];
    const bool left = !(a < 0.0);
    g.step[k] = a != 0.0 ? -1.0 / a : 0.0;
    g.offset[k] = a != 0.0 ? -double(tile_x0) : double(lx0 - 1);
    g.round[k] = left ? 1.0 : 0.0;
    g.min[k] = left ? lx0 : lx0 - 1;
    g.max[k] = left ? lx1 + 1 : lx1;
    g.beyond[k] = left ? -1 : 1;
    g.end[k] = left ? lx0 : lx1;
    g.none[k] = left ? lx1 + 1 : lx0 - 1;
    g.lo_cap[k] = left ? kHigh : lx0;
    g.hi_floor[k] = left ? lx1 : kLow;
  }
  return g;
}

struct RowSpans {
  int lo[kRowBlock], hi[kRowBlock];  // covered tile columns (lo > hi: none)
  int ok[kRowBlock];                 // 0: a guess missed, lo and hi mean nothing
};

// The spans of rows y..y + kRowBlock - 1 within tile columns [lx0, lx1], one row a lane:
// straight-line code over the rows (rows past the triangle's are computed and ignored).
[[gnu::always_inline]] inline void row_spans(const PixelPlanes& p, const SpanGuess& g,
                                             const TriangleInTile& s, int y, int lx0, int lx1,
                                             RowSpans& out) {
  const int x0 = s.tile_x0;
  for (int j = 0; j < kRowBlock; ++j) {
    int lo = lx0, hi = lx1, ok = 1;
    for (int k = 0; k < 3; ++k) {
      const double e = row_at(p.e[k], p.dedy[k], y + j);
      const int c = clamp_guess(e * g.step[k] + g.offset[k] + g.round[k], g.min[k], g.max[k]);
      const bool in_beyond = inside_at(e, p.dedx[k], p.owns_ties[k], x0 + c + g.beyond[k]);
      const bool in_c = inside_at(e, p.dedx[k], p.owns_ties[k], x0 + c);
      ok &= int(((c == g.end[k]) | !in_beyond) & ((c == g.none[k]) | in_c));
      lo = std::max(lo, std::min(c, g.lo_cap[k]));
      hi = std::min(hi, std::max(c, g.hi_floor[k]));
    }
    out.lo[j] = lo, out.hi[j] = hi, out.ok[j] = ok;
  }
}

// Columns begin..end-1 of a row (whole blocks), of which those in [lo, hi] are covered:
// test_fragment with the span's verdict for the edges'.
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void span_fragments(const TriangleInTile& s, const Row& r, int begin,
                                                  int end, int lo, int hi, float* __restrict depth,
                                                  std::int32_t* __restrict winner,
                                                  std::uint16_t* __restrict coverage) {
  for (int col = begin; col < end; ++col) {
    const bool covered = (col >= lo) & (col <= hi);
    const float z = float(r.z + double(s.tile_x0 + col) * s.dzdx);
    bool pass = covered;
    if constexpr (kDepthTest) {
      pass = covered & depth_test_passes(z, depth[col]);
      depth[col] = pass ? z : depth[col];
    }
    winner[col] = pass ? s.id : winner[col];
    if constexpr (kCount) coverage[col] = std::uint16_t(coverage[col] + (covered ? 1 : 0));
  }
}

// What the triangle's pixels in the tile columns lx0..lx1 share.
inline TriangleInTile in_tile(const PixelPlanes& p, const TileState& st, int lx0, int lx1,
                              std::int32_t id) {
  return {p.dedx[0],  p.dedx[1], p.dedx[2], p.dzdx, p.owns_ties[0], p.owns_ties[1], p.owns_ties[2],
          st.tile.x0, lx0,       lx1,       id};
}

// reference.cpp's "for every pixel in A" over the rows ly0..ly1 and columns lx0..lx1 of the
// tile (the triangle's box within it): the same edge values and z as plane_at_pixel.
//
// A narrow triangle (at most kPixelBlock columns; most of a dense mesh's): one block per row,
// the same columns in every row (from lx0, moved left where they would pass the tile's right
// edge).
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void narrow_rows(const PixelPlanes& p, int lx0, int lx1, int ly0,
                                               int ly1, std::int32_t id, TileState& st) {
  const TriangleInTile s = in_tile(p, st, lx0, lx1, id);
  const int ty0 = st.tile.y0;
  const int col0 = std::min(lx0, TileState::kSide - kPixelBlock);
  for (int ly = ly0; ly <= ly1; ++ly) {
    const int i = ly * TileState::kSide + col0;
    pixel_block<kDepthTest, kCount>(s, row_values(p, ty0 + ly), col0, st.depth + i, st.winner + i,
                                    st.coverage + i);
  }
}

// A wider triangle: in each row, the exact span of columns whose centres it covers (the fill
// rule's verdicts, found from a guess per edge; kRowBlock rows at a time), then the span's
// pixels with the depth test alone.
template <bool kDepthTest, bool kCount>
[[gnu::always_inline]] inline void wide_rows(const PixelPlanes& p, int lx0, int lx1, int ly0,
                                             int ly1, std::int32_t id, TileState& st) {
  const TriangleInTile s = in_tile(p, st, lx0, lx1, id);
  const auto at = [](int ly, int lx) { return ly * TileState::kSide + lx; };
  const int ty0 = st.tile.y0;
  const SpanGuess g = span_guess(p, s.tile_x0, lx0, lx1);
  for (int ly = ly0; ly <= ly1; ly += kRowBlock) {
    RowSpans spans;
    row_spans(p, g, s, ty0 + ly, lx0, lx1, spans);
    const int rows = std::min(kRowBlock, ly1 - ly + 1);
    for (int j = 0; j < rows; ++j) {
      const Row r = row_values(p, ty0 + ly + j);
      int lo = spans.lo[j], hi = spans.hi[j];
      if (!spans.ok[j]) [[unlikely]] {  // a guess missed: step to the verdicts' change
        lo = lx0, hi = lx1;
        if (!covered_span(s, r, g.step, lo, hi)) continue;
      }
      if (lo > hi) continue;
      const int i = at(ly + j, 0);
      span_fragments<kDepthTest, kCount>(s, r, lo & ~(kPixelBlock - 1),
                                         (hi + kPixelBlock) & ~(kPixelBlock - 1), lo, hi,
                                         st.depth + i, st.winner + i, st.coverage + i);
    }
  }
}

// The wide path, a function of its own: inlined into rasterize_in_tile, its stack frame and
// saved registers were paid by every narrow triangle too.
[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), gnu::noinline]] void
rasterize_wide(const PixelPlanes& p, int lx0, int lx1, int ly0, int ly1, std::int32_t id,
               TileState& st, bool depth_test, bool count_coverage) {
  if (depth_test) {
    if (count_coverage)
      wide_rows<true, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      wide_rows<true, false>(p, lx0, lx1, ly0, ly1, id, st);
  } else {
    if (count_coverage)
      wide_rows<false, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      wide_rows<false, false>(p, lx0, lx1, ly0, ly1, id, st);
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
  if (lx1 - lx0 >= kPixelBlock) {
    rasterize_wide(p, lx0, lx1, ly0, ly1, id, st, options.depth_test, options.count_coverage);
    return;
  }
  if (options.depth_test) {
    if (options.count_coverage)
      narrow_rows<true, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      narrow_rows<true, false>(p, lx0, lx1, ly0, ly1, id, st);
  } else {
    if (options.count_coverage)
      narrow_rows<false, true>(p, lx0, lx1, ly0, ly1, id, st);
    else
      narrow_rows<false, false>(p, lx0, lx1, ly0, ly1, id, st);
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
