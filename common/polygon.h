// polygon.h: a polygon of n corners (a face of an OBJ file, say) into n - 2 triangles.
//
// Ear clipping in the polygon's own plane: the corners are projected onto the plane
// perpendicular to the polygon's Newell normal, so a face that is not quite planar works too,
// and any simple polygon, convex or not, becomes triangles that tile it without overlapping.
#pragma once

#include <span>
#include <vector>

#include "common/math.h"

namespace rayster {

struct PolygonTriangulation {
  std::vector<uvec3> triangles;  // corner indices (0 .. n-1), each in the polygon's winding
  bool simple = true;  // false: no ear was left at some step (the polygon crosses itself, or
                       // has no area); the rest was cut anyway and its triangles may overlap
};

// Triangulates the polygon `corners` (in order around it). Always returns corners.size() - 2
// triangles (none for fewer than 3 corners), some of zero area where corners are collinear or
// repeated. The order, which is the primID order within an OBJ face:
//   the ear tip is tried at corner 1, 2, 3, ... in turn; when the corner tried is an ear, the
//   triangle (previous, tip, next) is cut off, the tip removed, and its next corner is tried;
//   when it is not, the next corner is tried. So a strictly convex polygon gives exactly the fan
//   (0, 1, 2), (0, 2, 3), ..., (0, n-2, n-1), as a fan-triangulating loader gives it, and a
//   concave one differs only from the first corner that is not an ear.
// Cost: an ear test checks only the reflex corners, so a convex polygon takes O(n) time; one
// with r reflex corners O(r) a test.
PolygonTriangulation triangulate_polygon(std::span<const vec3> corners);

}  // namespace rayster
