// options.h: the rasterizer's own settings, beside the shared RenderOptions (shading, --interp,
// --cull, --threads, --path) that every stage reads from the Frame and the shared
// OutputOptions (common/render_options.h).
#pragma once

#include <cstdint>
#include <string>

#include "common/render_options.h"

namespace rayster::raster {

// Which pixel centres exactly on an edge a triangle owns (a named setting, as in Mesa's
// softpipe). Coverage is "centre inside the triangle"; a centre *on* an edge needs a tie rule.
enum class FillRule {
  // Direct3D's and OpenGL implementations' rule, in image coordinates (y down): a centre on an
  // edge is inside when the edge is a *left* edge (the interior lies to its right, i.e. the
  // edge function grows with x) or a *top* edge (horizontal, interior below it). Two triangles
  // that share an edge lie on opposite sides of it, so exactly one of them owns each centre
  // on it: no cracks, no pixel drawn twice.
  TopLeft,
  // Every centre on an edge is inside: shared edges are drawn by both triangles. Only for
  // showing why a tie rule is needed (tests, lectures); not reachable from the command line.
  Inclusive,
};

// The order the triangles reach the z-buffer (--order): the submission order (object by
// object, primID by primID), its reverse, or a shuffle with a seed. With the depth test on, the
// final image does not depend on it (the z-buffer's point) except where two fragments have the
// very same window depth (GL_LESS keeps the first drawn); frames of --steps do.
enum class DrawOrder { Submission, Reverse, Shuffle };
struct Order {
  DrawOrder kind = DrawOrder::Submission;
  std::uint64_t seed = 1;  // Shuffle only
};

// The shared OutputOptions (keep_hits, aovs) and the rasterizer's own settings.
struct RasterOptions : OutputOptions {
  bool depth_test = true;  // false: --no-depth-test, last writer wins
  FillRule fill_rule = FillRule::TopLeft;
  bool count_coverage = false;  // also count fragments per pixel (overdraw; tests)
  // The fast path's bin tiles: side x side pixels, a multiple of 8 up to 128 (kBinTileSize).
  // No pixel depends on it (tests/test_raster_reference.cpp); only the speed does.
  int bin_size = 128;
  Order order;  // --order
};

std::string to_string(FillRule rule);       // "top-left", "inclusive"
std::string to_string(const Order& order);  // "submission", "reverse", "shuffle:SEED"

}  // namespace rayster::raster
