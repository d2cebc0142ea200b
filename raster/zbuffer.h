// zbuffer.h: stage 9, the depth test, and stage 10, resolving the winners into Hits.
//
// The seed's Z-buffer algorithm (a viewer looking down the z axis, bigger z is closer):
//
//   for each pixel (i, j): Z-buffer[i, j] <- FAR; Framebuffer[i, j] <- <background color>
//   for each triangle A, for each pixel (i, j) in A:
//     compute depth z of A at (i, j); color <- shader(A, i, j)
//     if z > Z-buffer[i, j] then Z-buffer[i, j] <- z; Framebuffer[i, j] <- color
//
// OpenGL's, which Rayster follows: window depth in [0, 1] (0 at the near plane, 1 at the far
// plane), glClearDepth(1.0), glDepthFunc(GL_LESS). That is the same algorithm with z flipped:
// the seed's z is -depth, FAR = 1 is its "~ -infinity", and "z > Z-buffer" is "depth < stored".
// Window depth is an increasing function of eye depth (z_ndc = A + B / d_eye, B < 0 for
// glm::perspective), so "smaller window depth" means "nearer" exactly as the ray caster's
// "smaller t".
//
// Two kept separately: the z-buffer holds *window* depth (float, [0, 1]; what is compared), the
// Hit holds *eye* depth (1 / interpolated 1/w: what the Z AOV and the ray caster report).
//
// The depth test is early: it runs in the rasterization loop, before any shading. Only the
// winner's identity is stored per pixel ("Framebuffer[i, j] <- color" becomes "winner[i, j] <-
// A"); stage 10 turns winners into Hits and the shared fragment stage shades each pixel once.
// For opaque surfaces that is the same image (see pipeline.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/hit.h"
#include "common/tiles.h"
#include "raster/setup.h"

namespace rayster::raster {

// lecture 04: what FAR is
inline constexpr float kDepthClear = 1.0f;  // glClearDepth(1.0): the far plane, the seed's FAR

// GL_LESS: the seed's "if z > Z-buffer[i, j]" with z flipped.
// lecture 04: the z-buffer test
inline bool depth_test_passes(float fragment_depth, float stored_depth) {
  return fragment_depth < stored_depth;
}

// The rasterizer's tiles: triangles are binned to these and each is drawn by one task.
inline constexpr int kBinTileSize = 128;

// What stage 10 needs of a drawn triangle: its name and the planes of 1/w and the weights.
struct ResolveSetup {
  TriangleRef ref;
  double ox = 0.0, oy = 0.0;
  Plane inv_w, b1, b2;
};
ResolveSetup resolve_setup(const TriangleSetup& s);

// The z-buffer and the winners of one tile, plus the setups of the triangles drawn into it.
struct TileState {
  static constexpr int kSide = kBinTileSize;
  static constexpr int kPixels = kSide * kSide;
  Tile tile{0, 0, 0, 0};
  alignas(64) float depth[kPixels];          // window depth, cleared to kDepthClear
  alignas(64) std::int32_t winner[kPixels];  // index into `drawn`; -1: background
  alignas(
      64) std::uint16_t coverage[kPixels];  // fragments per pixel (RasterOptions::count_coverage)
  std::vector<ResolveSetup> drawn;          // in submission order
  HitBuffer hits;  // stage 10's output for the tile, when it is shaded straight away
  int local_index(int x, int y) const { return (y - tile.y0) * kSide + (x - tile.x0); }

  // The seed's first loop: Z-buffer[i, j] <- FAR (the framebuffer is cleared when shaded).
  // The coverage counts are only needed with RasterOptions::count_coverage.
  void clear(const Tile& t, bool clear_coverage = true);
};

// Stage 10 for one pixel: the Hit of triangle `s` at pixel (x, y)'s centre. Eye depth is
// 1 / (interpolated 1/w) in both modes; the weights are (b/w) / (1/w) perspective-correctly or
// the screen-space weights with Interpolation::Affine.
Hit resolve_hit(const ResolveSetup& s, Interpolation interp, int x, int y);
// Stage 10 for a tile: every pixel's Hit (background where nothing was drawn) into `hits`.
void resolve_tile(const TileState& state, Interpolation interp, HitBuffer& hits);

}  // namespace rayster::raster
