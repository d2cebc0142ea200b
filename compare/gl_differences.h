// gl_differences.h: comparing one of our renders with OpenGL's (`rayster compare --with-gl`,
// docs/gl.md). OpenGL differs from both of ours in documented ways, by design; a GL pair is
// classified with tolerances that allow exactly those, and the report lists, per difference,
// how many pixels it explains, so nothing hides inside "agree":
//
//   vertex snapping   llvmpipe snaps window-space vertices to 1/2^subpixel_bits pixel
//                     (8 bits: 1/256) before it decides coverage, so a pixel centre within
//                     that distance of an edge may go to the other side: the edge, silhouette
//                     and crossing tie distances become one subpixel step instead of 1e-3 px
//   flat shading      GL_FLAT takes the colour lit at the provoking (last) vertex, Rayster's
//                     flat program lights the centroid: the same where neither the light
//                     direction nor the view vector depends on the point (directional lights,
//                     no local viewer); with positional lights or a local viewer the colour
//                     differs, and the colour checks of a flat GL pair are then not gated
#pragma once

#include <string>
#include <vector>

#include "common/scene.h"
#include "compare/compare.h"
#include "compare/gl_agreement.h"

namespace rayster::compare {

// kTolerances with the tie distances widened to one GL subpixel step.
Tolerances gl_tolerances(int subpixel_bits);

// Whether GL_FLAT's provoking-vertex lighting can differ from the centroid's on this scene.
bool flat_lighting_differs(const Scene& scene);

// The known differences of a GL pair, from the pair's result with the GL tolerances (`gl`)
// and with the standard ones (`strict`); also drops the colour checks of a flat pair where
// flat_lighting_differs (recomputing r.agree). `agreement`: the suite's measure (for the notes).
std::vector<KnownDifference> gl_known_differences(const CompareResult& strict, CompareResult& gl,
                                                  const GlAgreement& agreement, int subpixel_bits,
                                                  bool flat_differs);

}  // namespace rayster::compare
