// reference.h: the rasterizer as the seed's z-buffer slide reads, one triangle and one pixel
// at a time (reference.cpp). The render's fast loop (raster.h) must give the very same hits;
// tests/test_raster_reference.cpp proves it on every scene.
#pragma once

#include <array>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/render_counters.h"
#include "raster/assemble.h"
#include "raster/options.h"
#include "raster/setup.h"

namespace rayster::raster {

// What the reference loop computes for one triangle at pixel (x, y)'s centre: the three edge
// functions and each one's fill-rule verdict, and the depth from the z plane (--explain
// prints it; the fast loop computes the same numbers, tests/test_raster_reference.cpp).
struct PixelFragment {
  std::array<double, 3> e{};          // edge k's value; > 0 inside
  std::array<bool, 3> inside_edge{};  // each edge's verdict, fill rule included
  bool covered = false;               // all three: a fragment
  double z = 0.0;                     // window depth from the plane, in double
  float depth = 0.0f;                 // as the z-buffer compares and stores it
};
PixelFragment fragment_at(const PixelPlanes& p, int x, int y);

// Every triangle of the frame (objectID, primID) in the order --order draws them.
std::vector<TriangleRef> triangles_in_drawing_order(const Frame& frame, const Order& order);

// Stages 2-10 for the whole image: the visibility buffer. With `counters`, also counts what
// the loop did (triangles set up, fragments tested and written, depth-test failures).
HitBuffer rasterize_reference(const Frame& frame, const RasterOptions& options,
                              RenderCounters* counters = nullptr);

// Stages 2-12: rasterize_reference, then every pixel shaded one at a time (shade_pixels).
Framebuffer render_reference(const Frame& frame, const RasterOptions& options,
                             HitBuffer* hits = nullptr, RenderCounters* counters = nullptr);

}  // namespace rayster::raster
