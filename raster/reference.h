// reference.h: the rasterizer as the seed's z-buffer slide reads, one triangle and one pixel
// at a time (reference.cpp). The render's fast loop (raster.h) must give the very same hits;
// tests/test_raster_reference.cpp proves it on every scene.
#pragma once

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/render_counters.h"
#include "raster/options.h"

namespace rayster::raster {

// Stages 2-10 for the whole image: the visibility buffer. With `counters`, also counts what
// the loop did (triangles set up, fragments tested and written, depth-test failures).
HitBuffer rasterize_reference(const Frame& frame, const RasterOptions& options,
                              RenderCounters* counters = nullptr);

// Stages 2-12: rasterize_reference, then every pixel shaded one at a time (shade_pixels).
Framebuffer render_reference(const Frame& frame, const RasterOptions& options,
                             HitBuffer* hits = nullptr, RenderCounters* counters = nullptr);

}  // namespace rayster::raster
