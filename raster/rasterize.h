// rasterize.h: stage 8, rasterization ("the process of filling in the pixels inside of a
// polygon"), with the depth test of stage 9 in the same loop (early z).
//
// Incremental evaluation (seed: "during rasterization, the z value can be computed
// incrementally (fast!)"). Within a tile, every edge function and z are planes, so from the
// value at the tile's first pixel centre (the reference corner) each pixel is
//
//   E(x, y) = E(corner) + (y - y_tile) * dE/dy + (x - x_tile) * dE/dx
//
// one step down per row and one step right per pixel. The steps are added as exact multiples
// (a small integer times a double that has at most ~48 significant bits), never accumulated
// pixel after pixel, so the sum cannot drift, and a pixel's value depends only on the edge, its
// tile and the pixel, not on where a triangle's bounding box starts: the property that makes
// shared edges exact (setup.h). The corner itself is evaluated directly in double.
//
// The inner loop runs over a block of 8 pixels of a row, structure-of-arrays, with no
// branches (coverage and the depth test are masks and blends), which GCC auto-vectorizes; the
// function is compiled for AVX-512, AVX2 and baseline x86-64 and picked at load time.
#pragma once

#include <array>
#include <cstdint>

#include "common/tiles.h"
#include "raster/options.h"
#include "raster/setup.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

// Stage 8 + 9: the fragments of `s` inside state.tile; where a fragment passes the depth test
// (or always, without one) the z-buffer takes its depth and the pixel's winner becomes `id`
// (an index into state.drawn). With options.count_coverage, state.coverage counts fragments.
void rasterize_in_tile(const TriangleSetup& s, std::int32_t id, TileState& state,
                       const RasterOptions& options);

// What the inner loop computes at one pixel, exactly as it computes it (the same arithmetic,
// in the same order): for --explain and the tests.
struct FragmentProbe {
  std::array<double, 3> e{};          // edge function values at the pixel centre
  std::array<bool, 3> inside_edge{};  // each edge's verdict, fill rule included
  bool in_bounds = false;             // centre inside the bounding box
  bool covered = false;               // all of the above: a fragment
  double z = 0.0;                     // window depth from the z plane, in double
  float depth = 0.0f;                 // as the z-buffer compares and stores it
};
// `tile` must be the bin tile containing (x, y) (bin.h, tile_of): the reference corner.
FragmentProbe probe_fragment(const TriangleSetup& s, const Tile& tile, int x, int y);

}  // namespace rayster::raster
