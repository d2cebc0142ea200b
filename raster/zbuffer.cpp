// zbuffer.cpp: stage 10's resolve_hit, which the reference loop calls; the fast path's tile
// state and resolve_tile, which must equal resolve_hit pixel by pixel
// (tests/test_raster_reference.cpp; speed: docs/performance.md).
#include "raster/zbuffer.h"

#include <algorithm>
#include <bit>

namespace rayster::raster {

ResolveSetup resolve_setup(const TriangleSetup& s) {
  return {s.ref, s.ox, s.oy, s.inv_w, s.b1, s.b2};
}

void TileState::clear(const Tile& t, bool clear_coverage) {
  tile = t;
  // Z-buffer[i, j] <- FAR, for the tile (reference.cpp clears the whole image)
  std::fill(std::begin(depth), std::end(depth), kDepthClear);
  std::fill(std::begin(winner), std::end(winner), -1);
  if (clear_coverage) std::fill(std::begin(coverage), std::end(coverage), std::uint16_t(0));
  drawn.clear();
}

// lecture 06: the rasterizer's weights for blending the varyings
// lecture 09: perspective-correct (b/w) / (1/w), or affine screen-space weights
Hit resolve_hit(const ResolveSetup& s, Interpolation interp, int x, int y) {
  const double px = x + kPixelCenter - s.ox, py = y + kPixelCenter - s.oy;
  const double inv_w = s.inv_w.v0 + s.inv_w.dx * px + s.inv_w.dy * py;
  const double b1 = s.b1.v0 + s.b1.dx * px + s.b1.dy * py;
  const double b2 = s.b2.v0 + s.b2.dx * px + s.b2.dy * py;
  const double w = 1.0 / inv_w;  // the eye depth: w_clip = -z_eye for a perspective camera
  Hit hit;
  hit.object = s.ref.object;
  hit.prim = s.ref.prim;
  hit.depth = float(w);
  const double scale = interp == Interpolation::Perspective ? w : 1.0;  // (b/w) / (1/w)
  hit.b1 = float(b1 * scale);
  hit.b2 = float(b2 * scale);
  return hit;
}

namespace {

// The resolve's unit: 16 neighbouring pixels of a tile row (16 floats are one AVX-512 register).
constexpr int kResolveBlock = 16;
// A block with more runs of one winner than this is resolved one pixel at a time.
constexpr int kMaxBlockPasses = 4;

// One row's five hit arrays, from the block's first pixel.
struct HitRow {
  float* depth;
  std::int32_t* object;
  std::int32_t* prim;
  float* b1;
  float* b2;
};
#define RAYSTER_HIT_ROW(r) (r).depth, (r).object, (r).prim, (r).b1, (r).b2

// The lanes of a block whose winner is w, one bit each.
[[gnu::always_inline]] inline unsigned lanes_won_by(const std::int32_t* __restrict winner,
                                                    std::int32_t w) {
  unsigned m = 0;
  for (int k = 0; k < kResolveBlock; ++k) m |= unsigned(winner[k] == w) << k;
  return m;
}

// a where the mask is all ones, b where it is 0.
inline float blend(float a, float b, std::uint32_t m) {
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) |
                              (std::bit_cast<std::uint32_t>(b) & ~m));
}
inline std::int32_t blend(std::int32_t a, std::int32_t b, std::uint32_t m) {
  return std::int32_t((std::uint32_t(a) & m) | (std::uint32_t(b) & ~m));
}

// The number of runs of equal winners in a block (at least as many as its winners).
[[gnu::always_inline]] inline int runs_in(const std::int32_t* __restrict winner) {
  unsigned m = 0;
  for (int k = 1; k < kResolveBlock; ++k) m |= unsigned(winner[k] != winner[k - 1]) << k;
  return 1 + std::popcount(m);
}

// resolve_hit's arithmetic for the block's pixels from image column x on, stored where the
// winner is w (every lane when kAll): one loop of straight-line code, a pixel a lane.
template <bool kAll, bool kPerspective>
[[gnu::always_inline]] inline void resolve_block(const ResolveSetup& s, int x, int y,
                                                 const std::int32_t* __restrict winner,
                                                 std::int32_t w, float* __restrict depth,
                                                 std::int32_t* __restrict object,
                                                 std::int32_t* __restrict prim,
                                                 float* __restrict b1, float* __restrict b2) {
  // (The setup's values as locals: the stores below cannot change them.)
  const double py = y + kPixelCenter - s.oy, ox = s.ox;
  const Plane pw = s.inv_w, p1 = s.b1, p2 = s.b2;
  const std::int32_t obj = s.ref.object, pr = s.ref.prim;
  for (int k = 0; k < kResolveBlock; ++k) {
    const double px = (x + k) + kPixelCenter - ox;
    const double inv_w = pw.v0 + pw.dx * px + pw.dy * py;
    const double rw = 1.0 / inv_w;
    const double scale = kPerspective ? rw : 1.0;
    const float u = float((p1.v0 + p1.dx * px + p1.dy * py) * scale);
    const float v = float((p2.v0 + p2.dx * px + p2.dy * py) * scale);
    // Stored where it is the winner's, by a bit mask (docs/performance.md says why not a
    // select).
    const std::uint32_t m = kAll ? ~0u : 0u - std::uint32_t(winner[k] == w);
    depth[k] = blend(float(rw), depth[k], m);
    object[k] = blend(obj, object[k], m);
    prim[k] = blend(pr, prim[k], m);
    b1[k] = blend(u, b1[k], m);
    b2[k] = blend(v, b2[k], m);
  }
}

// The background's Hit where the winner is -1 (every lane when kAll).
template <bool kAll>
[[gnu::always_inline]] inline void background_block(const std::int32_t* __restrict winner,
                                                    float* __restrict depth,
                                                    std::int32_t* __restrict object,
                                                    std::int32_t* __restrict prim,
                                                    float* __restrict b1, float* __restrict b2) {
  const Hit h{};
  for (int k = 0; k < kResolveBlock; ++k) {
    const bool put = kAll || winner[k] < 0;
    depth[k] = put ? h.depth : depth[k];
    object[k] = put ? h.object : object[k];
    prim[k] = put ? h.prim : prim[k];
    b1[k] = put ? h.b1 : b1[k];
    b2[k] = put ? h.b2 : b2[k];
  }
}

}  // namespace

namespace {

// resolve_tile for one interpolation mode (a template parameter, so that no loop has to be
// split on it, which had left one of the copies scalar).
template <bool kPerspective>
[[gnu::always_inline]] inline void resolve_rows(const TileState& state, HitBuffer& hits) {
  const Interpolation interp = kPerspective ? Interpolation::Perspective : Interpolation::Affine;
  const Tile& t = state.tile;
  const int n = t.width();
  for (int y = t.y0; y < t.y1; ++y) {
    const std::int32_t* winner = state.winner + (y - t.y0) * TileState::kSide;
    const std::size_t row = hits.index(t.x0, y);
    const auto row_from = [&](int i) {
      return HitRow{hits.depth.data() + row + i, hits.object.data() + row + i,
                    hits.prim.data() + row + i, hits.b1.data() + row + i, hits.b2.data() + row + i};
    };
    // Blocks of pixels: one pass over a block won by one triangle (or by none, most blocks of
    // big triangles), a masked pass per winner in a block of a few, then pixel by pixel.
    int i = 0;
    for (; i + kResolveBlock <= n; i += kResolveBlock) {
      const HitRow out = row_from(i);
      const std::int32_t* __restrict wb = winner + i;
      const std::int32_t first = wb[0];
      unsigned pending = ~lanes_won_by(wb, first) & ((1u << kResolveBlock) - 1);
      if (pending == 0) {
        if (first < 0)
          background_block<true>(wb, RAYSTER_HIT_ROW(out));
        else
          resolve_block<true, kPerspective>(state.drawn[std::size_t(first)], t.x0 + i, y, wb, first,
                                            RAYSTER_HIT_ROW(out));
        continue;
      }
      if (runs_in(wb) > kMaxBlockPasses) {  // many small triangles: one pixel at a time
        for (int k = 0; k < kResolveBlock; ++k) {
          const std::int32_t wk = wb[k];
          const Hit h =
              wk < 0 ? Hit{} : resolve_hit(state.drawn[std::size_t(wk)], interp, t.x0 + i + k, y);
          out.depth[k] = h.depth, out.object[k] = h.object, out.prim[k] = h.prim, out.b1[k] = h.b1,
          out.b2[k] = h.b2;
        }
        continue;
      }
      // A pass per winner (at most kMaxBlockPasses: no more winners than runs).
      for (std::int32_t w = first;;) {
        if (w < 0)
          background_block<false>(wb, RAYSTER_HIT_ROW(out));
        else
          resolve_block<false, kPerspective>(state.drawn[std::size_t(w)], t.x0 + i, y, wb, w,
                                             RAYSTER_HIT_ROW(out));
        if (pending == 0) break;
        w = wb[std::countr_zero(pending)];
        pending &= ~lanes_won_by(wb, w);
      }
    }
    // The row's last pixels (a tile narrower than a whole number of blocks), one at a time.
    for (; i < n; ++i) {
      const std::int32_t w = winner[i];
      const Hit h = w < 0 ? Hit{} : resolve_hit(state.drawn[std::size_t(w)], interp, t.x0 + i, y);
      const HitRow out = row_from(i);
      out.depth[0] = h.depth, out.object[0] = h.object, out.prim[0] = h.prim, out.b1[0] = h.b1,
      out.b2[0] = h.b2;
    }
  }
}

}  // namespace

[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]] void resolve_tile(
    const TileState& state, Interpolation interp, HitBuffer& hits) {
  if (interp == Interpolation::Perspective)
    resolve_rows<true>(state, hits);
  else
    resolve_rows<false>(state, hits);
}

}  // namespace rayster::raster
