// depth_precision.h: whether a z-buffer can separate the depths the two images see (lecture 04,
// "depth precision"; docs/compare.md, "Depth precision").
//
// The rasterizer keeps window depth z_w = (z_ndc + 1) / 2 in a float, and for a perspective
// projection z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) d): nearly all of [0, 1] is spent
// near the eye, and a distant depth d maps to about 1 - n / d. With a large far/near ratio
// (near 1e-9, far 1e9) every visible depth rounds to 1.0, the value the buffer is cleared to,
// and GL_LESS rejects every fragment: the rasterizer draws nothing, as real OpenGL would; with
// a smaller one, two surfaces a little apart (a stripe on a floor) round to one window depth
// and the z-buffer orders them by drawing order. The ray caster compares eye depths in float
// (t), where no such crowding happens, so the two renderers disagree, correctly.
//
// This is a diagnosis, not a class: from the eye depths in the AOVs and the common camera, it
// works out the float window depth each surface has (as raster/viewport.h computes it, in
// double, then rounded to the z-buffer's float) and says how many covered pixels sit at the
// cleared far value, how many see two surfaces whose window depths are the same float, and
// how many of the mismatches that explains. The verdict names it when it explains any.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "common/camera.h"
#include "common/framebuffer.h"
#include "compare/classify.h"
#include "compare/tolerances.h"

namespace rayster::compare {

struct DepthPrecision {
  double near = 0.0, far = 0.0;
  double ratio = 0.0;       // far / near
  std::size_t covered = 0;  // pixels with a surface in at least one image
  // Covered pixels whose nearest surface's window depth is within
  // Tolerances::window_depth_steps floats of 1.0, the cleared value GL_LESS never passes.
  std::size_t at_far = 0;
  // Pixels where the images see two surfaces at unequal eye depths (not equal by the
  // tolerances) whose window depths are within window_depth_steps floats of each other.
  std::size_t merged = 0;
  std::size_t mismatches = 0;            // mismatch pixels
  std::size_t explained = 0;             // ... that are at_far or merged
  double nearest = 0.0, farthest = 0.0;  // eye depths of the nearest surfaces seen (covered)
  // The eye-depth step of one float step of window depth at `farthest`, relative to it
  // (infinity where the window depth is already 1.0): what the z-buffer can resolve there.
  double step_rel_at_farthest = 0.0;

  std::int64_t steps = 0;  // Tolerances::window_depth_steps, as used

  // The z-buffer cannot hold what is seen: at least half of the mismatches come from it
  // (the verdict then says so first; fewer are listed in the report only).
  bool limits() const { return explained > 0 && 2 * explained >= mismatches; }
};

// Float window depth of eye depth d under `camera`'s projection (raster/viewport.h's stage 5).
float window_depth(const Camera& camera, double d);

DepthPrecision depth_precision(const Framebuffer& a, const Framebuffer& b,
                               const Classification& classes, const Camera& camera,
                               const Tolerances& tol, int threads = 0);

nlohmann::json to_json(const DepthPrecision& p);
// One sentence for the verdict: "the z-buffer (float window depth) cannot separate ...".
std::string describe(const DepthPrecision& p);

}  // namespace rayster::compare
