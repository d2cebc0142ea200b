// zbuffer.cpp: stage 10's resolve_hit, which the reference loop calls; the fast path's tile
// state and resolve_tile, which must equal resolve_hit pixel by pixel
// (tests/test_raster_reference.cpp; speed: docs/performance.md).
#include "raster/zbuffer.h"

#include <algorithm>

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

// Runs shorter than this are resolved pixel by pixel (resolve_hit), longer ones in a vector loop.
constexpr int kShortRun = 4;

[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]] void resolve_tile(
    const TileState& state, Interpolation interp, HitBuffer& hits) {
  const Tile& t = state.tile;
  const bool perspective = interp == Interpolation::Perspective;
  for (int y = t.y0; y < t.y1; ++y) {
    const std::int32_t* winner = state.winner + (y - t.y0) * TileState::kSide;
    const std::size_t row = hits.index(t.x0, y);
    float* __restrict depth = hits.depth.data() + row;
    std::int32_t* __restrict object = hits.object.data() + row;
    std::int32_t* __restrict prim = hits.prim.data() + row;
    float* __restrict b1 = hits.b1.data() + row;
    float* __restrict b2 = hits.b2.data() + row;
    const auto put = [&](int k, const Hit& h) {
      depth[k] = h.depth, object[k] = h.object, prim[k] = h.prim, b1[k] = h.b1, b2[k] = h.b2;
    };
    const int n = t.width();
    // Runs of pixels won by the same triangle (long ones on big triangles): the same
    // arithmetic as resolve_hit, pixel by pixel, in one loop over the run.
    for (int i = 0; i < n;) {
      const std::int32_t w = winner[i];
      int j = i + 1;
      while (j < n && winner[j] == w) ++j;
      if (w < 0) {
        for (int k = i; k < j; ++k) put(k, Hit{});
      } else {
        const ResolveSetup& s = state.drawn[std::size_t(w)];
        if (j - i < kShortRun) {  // a few pixels of a small triangle: one at a time
          for (int k = i; k < j; ++k) put(k, resolve_hit(s, interp, t.x0 + k, y));
          i = j;
          continue;
        }
        const double py = y + kPixelCenter - s.oy;
        const int x0 = t.x0;
        for (int k = i; k < j; ++k) {
          const double px = (x0 + k) + kPixelCenter - s.ox;
          const double inv_w = s.inv_w.v0 + s.inv_w.dx * px + s.inv_w.dy * py;
          const double rw = 1.0 / inv_w;
          const double scale = perspective ? rw : 1.0;
          depth[k] = float(rw);
          b1[k] = float((s.b1.v0 + s.b1.dx * px + s.b1.dy * py) * scale);
          b2[k] = float((s.b2.v0 + s.b2.dx * px + s.b2.dy * py) * scale);
        }
        std::fill(object + i, object + j, s.ref.object);
        std::fill(prim + i, prim + j, s.ref.prim);
      }
      i = j;
    }
  }
}

}  // namespace rayster::raster
