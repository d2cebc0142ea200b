// shading_ties.h: agreeing pixels whose colours are nevertheless apart, because the point
// both renderers found lies on a discontinuity of the shading: a texel boundary under nearest
// filtering, the edge of a spotlight's cone (spot_i jumps from c^e to 0), the facing step of
// the highlight (f_i). There, a difference in the last bit of the barycentrics is a different
// colour, a coin flip like a pixel centre on a shared edge.
//
// The test is on positions, not colours: both hits are on the same triangle, and their points
// (the barycentrics applied to the triangle's eye-space corners, projected with the common
// camera) are within Tolerances::shading_tie_px of each other. A mutation such as affine
// interpolation moves the rasterizer's point by many pixels, so it is never a shading tie.
// It needs the hits (barycentrics): scene mode only.
#pragma once

#include <cstddef>

#include "common/frame.h"
#include "common/hit.h"
#include "compare/classify.h"
#include "compare/color_stats.h"
#include "compare/tolerances.h"

namespace rayster::compare {

// Distance in pixels between the points of two hits on the same triangle.
double hit_separation_px(const Frame& frame_a, const Hit& a, const Frame& frame_b, const Hit& b);

// Reclassifies as ShadingTie every SameTriangle pixel whose colour difference (diff.per_pixel,
// see add_per_pixel) is over Tolerances::max_color_diff and whose two hits are the same
// point. Returns how many.
std::size_t find_shading_ties(Classification& classes, const ColorDifference& diff,
                              const Frame& frame_a, const HitBuffer& hits_a, const Frame& frame_b,
                              const HitBuffer& hits_b, const Tolerances& tol);

}  // namespace rayster::compare
