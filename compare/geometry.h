// geometry.h: the scene geometry the tie classes are checked against (docs/compare.md,
// "Classes"): which triangles of a mesh share a vertex, by index or by position (meshes split
// vertices at seams), and how far a pixel centre lies from a triangle's boundary or from the
// edge two triangles share, in pixels.
//
// Triangles are taken in clip space from the frame's vertex stage (ShadedObject::p_clip, the
// very vertices both renderers start from), clipped against the near and far planes in
// homogeneous coordinates before the divide, and projected with the common Camera into image
// coordinates (x right, y down, pixel centres at +0.5). The compare tool does this on its own,
// in double precision, rather than asking either renderer.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "common/camera.h"
#include "common/frame.h"

namespace rayster::compare {

using glm::dvec2;
using glm::dvec4;

inline constexpr double kFar = std::numeric_limits<double>::infinity();

// Where an edge of a clipped triangle comes from: one of the triangle's own edges (corner k
// to corner k + 1), or the near or far plane that cut it.
enum EdgeSource : std::int8_t { kEdge0 = 0, kEdge1 = 1, kEdge2 = 2, kNearPlane = 3, kFarPlane = 4 };

// A convex polygon in image coordinates: a clipped triangle (up to 5 corners after the near
// and far planes), a clipped segment (2) or a point (1); count 0 when nothing is left.
// source[i] says where the edge from v[i] to v[i + 1] comes from (triangles only).
struct ImagePolygon {
  int count = 0;
  std::array<dvec2, 6> v{};
  std::array<EdgeSource, 6> source{};
};

// Clips the polygon (clip-space corners, in order) against near (z >= -w) and far (z <= w),
// then divides and applies the viewport. `n` is 1, 2 or 3.
ImagePolygon clip_and_project(std::span<const dvec4> p_clip, const Camera& camera);

double distance_to_segment(dvec2 p, dvec2 a, dvec2 b);
// Distance from p to the polygon's boundary: its edges (or its point, or its one segment).
// Infinity for an empty polygon. With `edges`, only the edges whose source is in the mask
// (bit k for EdgeSource k) count.
double distance_to_boundary(dvec2 p, const ImagePolygon& polygon, unsigned edges = 0x1f);
// Whether p lies inside the convex polygon (either winding; on the boundary counts).
bool inside(dvec2 p, const ImagePolygon& polygon);

// Which corners (0, 1, 2) of triangle p coincide with corners of triangle q.
struct SharedCorners {
  int count = 0;              // 0: not adjacent; 1: a vertex; 2: an edge; 3: the same corners
  std::array<int, 3> of_p{};  // corners of p, in p's order
};

class SceneGeometry {
 public:
  // `position_rel`: Tolerances::position_rel (split vertices).
  SceneGeometry(const Frame& frame, float position_rel);
  ~SceneGeometry();

  const Frame& frame() const { return *frame_; }
  bool contains(int object, int prim) const;
  // Corners shared by two triangles of one object: the same vertex index, or the same
  // object-space position (within position_rel of the mesh's size).
  SharedCorners shared_corners(int object, int p, int q) const;
  // The triangle, clipped and projected.
  ImagePolygon triangle(int object, int prim) const;
  // Which of the triangle's edges are part of the surface's outline seen from the eye (bit k
  // for edge k, corner k to k + 1), plus the near and far plane bits: an edge no other
  // triangle of the mesh shares (by position) with the same facing. Across an edge shared
  // with a triangle of the same facing the surface goes on (an interior edge); across one
  // shared with a triangle of the other facing it folds away (the silhouette of a closed mesh).
  // A duplicate of the triangle (the same corners) counts as no neighbour.
  unsigned outline_edges(int object, int prim) const;
  // How fast eye depth changes across the image on the triangle's plane at p_image: the
  // larger of |d(p + e/2) - d(p - e/2)| for e one pixel along x and along y (scene units per
  // pixel); infinite for a plane seen edge-on.
  double depth_gradient(int object, int prim, dvec2 p_image) const;
  // Whether two triangles (of any objects) lie in one plane: each one's corners within
  // `rel` times the largest corner's distance from the eye of the other's plane, in eye
  // space (the vertex stage's v_e, float: their rounding grows with that distance). False
  // for a degenerate triangle, which has no plane.
  bool coplanar(int object_a, int prim_a, int object_b, int prim_b, double rel) const;
  // The corners of triangle `prim` listed in `shared`, clipped and projected: a segment for a
  // shared edge, a point for a shared vertex (empty when clipped away).
  ImagePolygon shared_feature(int object, int prim, const SharedCorners& shared) const;

 private:
  dvec4 clip_vertex(int object, int prim, int corner) const;
  struct EdgeIndex;  // per object, built on first use: edges keyed by welded vertices
  const EdgeIndex& edge_index(int object) const;

  const Frame* frame_;
  std::vector<float> position_eps_;  // per object: position_rel * bounding-box diagonal
  mutable std::vector<std::once_flag> edge_once_;
  mutable std::vector<std::unique_ptr<EdgeIndex>> edges_;
};

}  // namespace rayster::compare
