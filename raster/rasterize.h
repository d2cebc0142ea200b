// rasterize.h: stage 8, rasterization ("the process of filling in the pixels inside of a
// polygon"), with the depth test of stage 9 in the same loop (early z).
//
// The fast version of raster/reference.cpp's loop, which it must equal bit for bit
// (tests/test_raster_reference.cpp); why it is fast: docs/performance.md, "Rasterizer".
//
// Each edge function and z is evaluated at a pixel as plane_at_pixel (setup.h) does it: from
// the image's first pixel centre, one row step per row and one column step per pixel, so a
// value depends on the triangle and the pixel only, never on the tile that draws it.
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
// in the same order), for the tests that hold it to reference.cpp's fragment_at.
struct FragmentProbe {
  std::array<double, 3> e{};          // edge function values at the pixel centre
  std::array<bool, 3> inside_edge{};  // each edge's verdict, fill rule included
  bool in_bounds = false;             // centre inside the bounding box
  bool covered = false;               // all of the above: a fragment
  double z = 0.0;                     // window depth from the z plane, in double
  float depth = 0.0f;                 // as the z-buffer compares and stores it
};
FragmentProbe probe_fragment(const TriangleSetup& s, int x, int y);

}  // namespace rayster::raster
