// warped_geometry.h: the scene's triangles carried into NDC, the space where "all the rays are
// parallel" (seed, "Warping space": "warp all of space so that all the rays are parallel, then
// drop z"). This is what `rayster raycast --warped` casts its orthographic rays into
// (raycast/warped.h); the geometry part lives here, without Embree, so it can be tested alone.
//
// The warp is the projective transform the shared vertex stage already applied: every vertex's
// gl_Position (ShadedObject::p_clip) divided by its w. A pinhole ray through a pixel centre
// becomes, after the warp, the line x_ndc, y_ndc = const along z_ndc: parallel rays.
//
// The divide is only defined in front of the eye. A triangle that crosses the near plane has a
// part with z_clip < -w_clip (its w may even be <= 0: behind the eye), and dividing such a
// vertex would fold it onto the wrong side of the image. So, exactly as the rasterizer does
// (raster/clip.h), each such triangle is clipped against the near plane z_clip >= -w_clip in
// homogeneous clip space BEFORE the divide (Sutherland-Hodgman with one plane), and the pieces
// are divided instead. Every vertex of a piece carries its weights relative to the ORIGINAL
// triangle, so a hit on a piece still names that triangle and blends its three vertices.
//
// Why a clipper of its own and not raster/clip.h's: raycast/ must not depend on raster/ (the
// two answers to "which surface is visible" stand side by side on common/, never on each
// other), and the rasterizer's clipper also clips against the far plane and a guard band and
// is being tuned for speed. The near plane is the only one the warp needs: the far plane is
// z_ndc = 1, which the parallel rays stop at themselves (t = 2 from z_ndc = -1), and x, y
// need no clipping because a ray only visits the pixel centres inside the image. The numerics
// are the rasterizer's: double precision, the crossing computed from the inside vertex.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/frame.h"

namespace rayster::raycast {

// A vertex on its way through near-plane clipping.
struct WarpClipVertex {
  glm::dvec4 p_clip{0.0};   // homogeneous clip coordinates (gl_Position)
  glm::dvec3 weights{0.0};  // barycentric weights of the original triangle's vertices 0, 1, 2
};

// Clips triangle `in` (mesh winding order) against the near plane z_clip >= -w_clip.
// Returns the number of polygon vertices written to `out`: 0 (all of it nearer than near, or
// behind the eye), 3 (the triangle itself, or a smaller triangle), or 4 (a quad). The polygon
// keeps the triangle's winding; draw it as the fan (0, 1, 2), (0, 2, 3).
int clip_near(const std::array<WarpClipVertex, 3>& in, std::array<WarpClipVertex, 4>& out);

// One object's triangles in NDC, as Embree will see them (one geometry per object).
struct WarpedMesh {
  // NDC positions, x right, y up, z from -1 (near) to 1 (far): first one per mesh vertex (a
  // vertex that is not in front of the near plane gets (0, 0, 0) and is used by no piece),
  // then the vertices made by clipping; plus one padding element (Embree reads 16 bytes).
  std::vector<glm::vec3> p_ndc;
  // Per vertex (same numbering): w_clip, which is the vertex's eye depth d = -z_eye. The
  // perspective-correct barycentrics and the hit's eye depth come from these (1/w is what
  // interpolates linearly across the warped triangle).
  std::vector<float> w_clip;
  // The pieces Embree intersects (the Embree primIDs), in the mesh's winding order.
  std::vector<glm::uvec3> pieces;
  std::vector<std::int32_t> prim;  // per piece: primID of the original triangle
  // Per piece: -1 when the piece is the original triangle itself (weights (1,0,0), (0,1,0),
  // (0,0,1) at its corners, the common case), else the index in `corner_weights` of the
  // weights of its three corners relative to the original triangle (3 consecutive entries).
  std::vector<std::int32_t> corners;
  std::vector<glm::dvec3> corner_weights;

  // What the warp did to this object's triangles, for the command's summary and the tests.
  std::size_t triangles_kept = 0;     // whole triangles, in front of the near plane
  std::size_t triangles_clipped = 0;  // crossing the near plane: cut into 1 or 2 pieces
  std::size_t triangles_dropped = 0;  // entirely nearer than near or behind the eye
  std::size_t triangles_culled = 0;   // back faces, with cull_back

  std::size_t piece_count() const { return pieces.size(); }
};

// Warps one object of the frame into NDC. With cull_back, back faces (the shared facing,
// ShadedObject::triangles[prim].front_facing, as the rasterizer and the ray caster use it)
// are left out, as OpenGL's glCullFace(GL_BACK) drops them before clipping.
WarpedMesh warp_object(const ShadedObject& object, bool cull_back);

// The hit a warped piece hands the shared fragment stage: the original triangle's primID,
// perspective-correct barycentrics (b1, b2) of its vertices 1 and 2, and the eye depth.
struct WarpedHitPoint {
  std::int32_t prim = -1;
  double b1 = 0.0, b2 = 0.0;  // perspective-correct, relative to the original triangle
  double depth = 0.0;         // eye depth d = -z_eye
};

// From Embree's (u, v) on piece `piece` (screen-space barycentrics of the piece's vertices 1
// and 2: in NDC, where the rays are parallel, barycentrics are those of the flat image, not of
// the surface) to the surface's own: divide each corner's weight by its w, renormalise
// (seed, "Texture mapping and the z-buffer": perspective-correct interpolation), then map the
// piece's corners to the original triangle's vertices. The eye depth is 1 / (sum s_k / w_k).
WarpedHitPoint warped_hit_point(const WarpedMesh& mesh, std::uint32_t piece, float u, float v);

}  // namespace rayster::raycast
