// teapot.h: Newell's Utah teapot, tessellated from its 32 bicubic Bezier patches.
//
// Internal to common/ (shapes.cpp calls it for TeapotShape); tests may use it too.
#pragma once

#include "common/mesh.h"

namespace rayster {

// The published data set: 32 patches of 4 x 4 control points, 306 distinct points.
inline constexpr int kTeapotPatchCount = 32;
inline constexpr int kTeapotPointCount = 306;

// The patch data's own units (z up): the base at z = 0, the top of the lid knob at z = 3.15.
inline constexpr float kTeapotDataHeight = 3.15f;

// Tessellates the teapot y up: base on y = 0, top of the lid knob at y = size, body around the
// y axis, spout toward +x. Expects size > 0 and subdivisions >= 1 (tessellate() checks them).
// The vertex and triangle order is documented above the definition in teapot.cpp.
Mesh tessellate_teapot(float size, int subdivisions);

}  // namespace rayster
