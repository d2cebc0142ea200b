// classify.h: per pixel, from the two AOV sets (objectID, primID, Z), which class the
// difference between the renderers falls in (docs/conventions.md, "Comparing the two"; the rules,
// in order, are in docs/compare.md, "Classes"):
//
//   agree           the same triangle at the same depth, or background in both
//   edge tie        two triangles of one object that share an edge or a vertex, at equal
//                   depth, with the pixel centre on (within a tolerance of) what they share
//   crossing tie    two surfaces that cross at this pixel: both cover the pixel centre and
//                   their depths are equal (the curve where interpenetrating surfaces meet)
//   coplanar tie    two triangles on one plane (within Tolerances::coplanar_rel) that both
//                   cover the pixel centre at equal depth: coincident or overlapping surfaces
//                   (a duplicated face, a face and its reversed copy, two quads on one plane),
//                   where which one each renderer reports is a coin flip over a whole area.
//                   Scene-checked only; the gate passes them when their colours agree
//   silhouette tie  the outline of the nearer surface passes through the pixel centre (within
//                   a tolerance of an outline edge of the hit triangle, or of the near or far
//                   plane that cuts it): one image has that surface, the other what lies
//                   behind it, background (docs/conventions.md's case) or another surface. An edge
//                   inside the surface is no outline: seeing past it is a crack (mismatch)
//   shading tie     the same triangle at the same point (within a tolerance, in pixels) but a
//                   colour over the bound: the point sits on a discontinuity of the shading (a
//                   nearest-filtered texel boundary, a spotlight's cone, the highlight's
//                   facing step). Found after the colour statistics, from the hits' barycentrics,
//                   so in scene mode only (shading_ties.h)
//   mismatch        anything else: another object in front, another triangle of the same
//                   object in front, a depth disagreement on the same triangle, or coverage
//
// Side "a" and side "b" are the two AOV sets: in scene mode the ray caster and the
// rasterizer, in file mode the first and the second file. Depths are equal when they differ
// by no more than Tolerances' depth terms (see depths_equal).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/framebuffer.h"
#include "compare/geometry.h"
#include "compare/tolerances.h"

namespace rayster::compare {

enum class PixelClass : std::uint8_t {
  Agree,
  EdgeTie,
  CrossingTie,
  CoplanarTie,
  SilhouetteTie,
  ShadingTie,
  Mismatch
};
inline constexpr int kClassCount = 7;

// The class and why: one value per pixel.
enum class Detail : std::uint8_t {
  BothBackground,   // agree: no surface in either image
  SameTriangle,     // agree: same object, same triangle, equal depth
  SharedEdge,       // edge tie: the two triangles share an edge (by index or position)
  SharedVertex,     // edge tie: they share one vertex
  NearbyTriangle,   // edge tie without a scene: each image shows the other's triangle within 1 px
  Crossing,         // crossing tie: two surfaces, both over the pixel centre, at equal depth
  Coplanar,         // coplanar tie: two triangles on one plane, both over the pixel centre
  SilhouetteA,      // silhouette tie: a surface in a, background in b
  SilhouetteB,      // silhouette tie: background in a, a surface in b
  SilhouetteOverA,  // silhouette tie: a has the nearer surface, b the one behind it
  SilhouetteOverB,  // silhouette tie: b has the nearer surface, a the one behind it
  ShadingTie,       // shading tie: same triangle, same point, colours apart (a discontinuity)
  OtherObject,      // mismatch: a different object in front
  OtherTriangle,    // mismatch: another triangle of the same object in front
  Depth,            // mismatch: the same triangle at different depths
  CoverageA,        // mismatch: a surface only in a, not at its triangle's boundary
  CoverageB,        // mismatch: a surface only in b
  CrackInA,         // mismatch: a sees past b's surface through an edge inside it (not watertight)
  CrackInB,         // mismatch: b sees past a's surface through an edge inside it
};
inline constexpr int kDetailCount = 19;

PixelClass class_of(Detail d);
std::string_view name(PixelClass c);  // "agree", "edge tie", ...
std::string_view key(PixelClass c);   // "agree", "edge_tie", ... (report.json)
std::string_view name(Detail d);      // "same triangle", "shared edge", ...
std::string_view key(Detail d);       // "same_triangle", "shared_edge", ...

struct Classification {
  int width = 0, height = 0;
  bool geometry_checked = false;  // a scene was given: ties checked against its triangles
  std::vector<Detail> detail;     // per pixel, row by row from the top
  // Per pixel: |d_a - d_b| / max(d_a, d_b) where both have a surface, else -1.
  std::vector<float> depth_rel;
  // Per pixel, for ties and coverage mismatches checked against the scene: the distance in
  // pixels from the pixel centre to the shared edge or the triangle boundary; else -1.
  std::vector<float> distance_px;

  std::array<std::size_t, kDetailCount> detail_counts{};
  std::array<std::size_t, kClassCount> class_counts{};
  std::size_t covered = 0;           // pixels with a surface in at least one image
  float max_depth_rel_agree = 0.0f;  // largest depth_rel over SameTriangle pixels
  // Largest |d_a - d_b| / (the depth tolerance) over SameTriangle pixels: how much of the
  // tolerance agreement used (an upper bound where the relative test alone passed).
  double max_depth_usage = 0.0;
  double max_tie_distance_px = 0.0;  // largest distance_px over tie pixels

  // Moves pixel i to another detail, keeping the counts right.
  void reclassify(std::size_t i, Detail d);

  std::size_t count(PixelClass c) const { return class_counts[std::size_t(c)]; }
  std::size_t count(Detail d) const { return detail_counts[std::size_t(d)]; }
  std::size_t pixel_count() const { return detail.size(); }
};

// Classifies every pixel. `geometry` (may be null) is the scene the AOVs were rendered from;
// without it the tie classes fall back to the image-based rules of docs/compare.md.
// Both framebuffers must have the same size. Rows run in parallel (`threads`, 0 = all).
Classification classify(const Framebuffer& a, const Framebuffer& b, const SceneGeometry* geometry,
                        const Tolerances& tol, int threads = 0);

// Whether two eye depths are equal within the tolerances (both finite); `gradient`: the
// surface's depth change per pixel (0: the relative and absolute terms only).
bool depths_equal(double da, double db, const Tolerances& tol, double gradient = 0.0);

}  // namespace rayster::compare
