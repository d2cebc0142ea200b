// explain.h: `rayster raster --explain X,Y`, the z-buffer loop watched at one pixel.
//
// For the pixel, every triangle whose screen bounding box covers it, in drawing order, run
// through the reference loop's own functions (raster/reference.cpp: assemble, clip_to_window,
// setup_triangle, fragment_at, depth_test_passes, resolve_hit): its vertices in every space,
// what clipping did, the edge functions at the pixel centre and the fill rule's verdict, the
// z plane's gradients, the barycentrics in screen space and corrected for perspective, the
// fragment's depth, and the depth test against what the z-buffer held at that moment. Then
// the winner, checked against the full render's, and the shared shading explanation
// (common/shading_explain.h). Beside `rayster raycast --explain X,Y` it shows the two loops
// side by side: the ray caster loops over triangles for one ray; the rasterizer meets the same
// triangles one by one.
#pragma once

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/hit.h"
#include "common/shading_explain.h"
#include "common/tiles.h"
#include "raster/clip.h"
#include "raster/options.h"
#include "raster/reference.h"
#include "raster/setup.h"

namespace rayster::raster {

// One piece of a triangle (the whole triangle unless clipping cut it) at the pixel.
struct PieceAtPixel {
  int piece = 0;           // index in the clipped polygon's fan
  WindowTriangle window;   // stage 5's output
  TriangleSetup setup;     // stage 6's
  PixelFragment fragment;  // stage 8's, at this pixel (reference.cpp)
  // The z plane's steps per pixel, and its value one pixel right: z + dz/dx (the incremental
  // step) beside the plane evaluated at (x + 1, y) directly.
  double dzdx = 0.0, dzdy = 0.0;
  double z_right_stepped = 0.0, z_right_direct = 0.0;
  std::array<double, 3> screen_weights{};  // of the piece's own vertices, linear in the image
  std::array<double, 3> affine_weights{};  // of the original triangle, linear in the image
  Hit hit;                    // stage 10: perspective-correct (or affine) weights, eye depth
  bool tested = false;        // a fragment reached the depth test
  float stored_depth = 1.0f;  // what Z-buffer[i, j] held at that moment
  std::optional<std::size_t> stored_winner;  // whose depth that was (index into triangles)
  bool passed = false;  // it passed (and wrote), or without a depth test was drawn
};

struct TriangleAtPixel {
  std::size_t sequence = 0;  // submission index (object by object, primID by primID)
  TriangleRef ref;
  std::array<vec3, 3> p_object{}, p_world{}, p_eye{};
  std::array<vec4, 3> p_clip{};
  std::array<std::optional<vec3>, 3> p_ndc, p_window;  // only in front of the eye (w > 0)
  bool front_facing = true;
  bool culled = false;               // --cull back dropped it at primitive assembly
  ClippedPolygon polygon;            // what clipping did
  std::vector<PieceAtPixel> pieces;  // the pieces whose bounding box covers the pixel
};

struct RasterExplanation {
  ivec2 pixel{0};
  RasterOptions options;
  Tile tile{0, 0, 0, 0};  // the fast path's bin tile holding the pixel (no value depends on it)
  std::vector<TriangleAtPixel> triangles;
  std::optional<std::size_t> winner;  // index into triangles
  std::optional<std::size_t> winner_piece;
  Hit hit;                   // the winner's Hit (background if none)
  float final_depth = 1.0f;  // the z-buffer at the end
  Hit render_hit;            // what the full render stored for this pixel
  bool matches_render = true;
  std::optional<ShadingExplanation> shading;
};

// Throws InputError when the pixel is outside the image.
RasterExplanation explain_pixel(const Frame& frame, const RasterOptions& options, ivec2 pixel);

std::string to_string(const RasterExplanation& e, const Frame& frame);
nlohmann::json to_json(const RasterExplanation& e, const Frame& frame);

}  // namespace rayster::raster
