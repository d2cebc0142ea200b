// tolerances.h: every number `rayster compare` decides with, in one place. Each is printed in
// every report (report.json "tolerances", report.html) and justified in docs/compare.md,
// "Tolerances", with the measurements behind it.
//
// Two kinds of numbers:
//   classification  when is a difference between the renderers a *tie* (a coin flip that
//                   floating point is entitled to), not a disagreement?
//   gate            how many ties and how much colour difference may an image have and still
//                   count as "the renderers agree" (exit code 0)?
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace rayster::compare {

struct Tolerances {
  // --- classification -------------------------------------------------------------------
  // Two eye depths are equal when
  //   |d_a - d_b| <= depth_abs + depth_rel * max(d_a, d_b) + depth_px * g
  // with g the surface's depth gradient (eye depth per pixel across the image: large where a
  // surface is seen at a grazing angle, where a tiny sideways error is a large depth error).
  // Used by every tie class, and on the same triangle (else: a depth mismatch); also to
  // tell a surface cut by the near or far plane at this pixel (depth equal to near or far).
  float depth_rel = 2e-5f;
  float depth_abs = 1e-6f;  // scene units; only matters for depths near 0 (never below near)
  double depth_px = 0.01;   // pixels
  // Edge tie: the pixel centre lies within edge_tie_px pixels of the edge (or the vertex)
  // the two triangles share, projected with the common camera.
  double edge_tie_px = 1e-3;
  // Silhouette tie: the pixel centre lies within silhouette_px pixels of an outline edge of
  // the nearer surface's triangle (after clipping it against the near and far planes and
  // projecting it). Crossing tie: within it of both triangles (or inside them).
  double silhouette_px = 1e-3;
  // Shading tie: both hits are the same point of the same triangle within shading_tie_px
  // pixels (their barycentrics projected with the common camera) and yet their colours are
  // apart: the point lies on a discontinuity of the shading.
  double shading_tie_px = 1e-3;
  // Coplanar tie: two triangles lie in one plane when each one's corners are within
  // coplanar_rel times the largest corner's distance from the eye of the other's plane (eye
  // space; float vertices of different objects, transformed by different model matrices,
  // round relative to that distance).
  double coplanar_rel = 1e-5;
  // Depth precision (a diagnosis, depth_precision.h): a z-buffer cannot order two window
  // depths this many floats apart or fewer, nor keep one this close to 1.0 (the cleared far
  // value) from 1.0: each vertex's window depth is rounded to float (half a step), the
  // interpolated value rounded again.
  std::int64_t window_depth_steps = 2;
  // Split vertices (seams): two vertices of one mesh are the same point when their
  // object-space positions differ by at most position_rel times the mesh's bounding-box
  // diagonal.
  float position_rel = 1e-5f;

  // --- the gate -------------------------------------------------------------------------
  std::size_t max_mismatches = 0;  // pixels of class mismatch
  // Ties as a fraction of the covered pixels (a surface in at least one image); each tie
  // class may have at least min_ties pixels whatever its fraction (in a small image a
  // fraction of the pixels is less than one pixel).
  std::size_t min_ties = 3;
  double max_edge_tie_fraction = 1e-3;
  double max_crossing_tie_fraction = 1e-3;
  double max_silhouette_tie_fraction = 1e-3;
  double max_shading_tie_fraction = 1e-4;
  // Colour difference over the agreeing surface pixels (same triangle in both), per channel,
  // colours in [0, 1]: the largest and the root mean square.
  float max_color_diff = 1.0f / 255.0f;
  float max_color_rms = 0.01f / 255.0f;
};

// The tolerances every run uses (there is deliberately no option to loosen them).
inline constexpr Tolerances kTolerances{};

nlohmann::json to_json(const Tolerances& t);
// One line per number, with what it means ("depth_rel 2e-05  eye depths equal within ...").
std::string to_string(const Tolerances& t);

}  // namespace rayster::compare
