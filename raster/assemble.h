// assemble.h: stage 2, primitive assembly (seed, "Old pipeline": "v_i^1, v_i^2, v_i^3 ->
// triangle"). The vertex stage has shaded every vertex once; here three of them, fetched by
// the mesh's indices, become one triangle in homogeneous clip space.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

#include "common/frame.h"

namespace rayster::raster {

// Which triangle of the scene: objectID and primID, exactly what the Hit will carry.
struct TriangleRef {
  std::int32_t object = -1;  // index in frame.objects (scene order)
  std::int32_t prim = -1;    // triangle index in the object's mesh
};

// A vertex on its way through clipping. Clip coordinates are an affine image of object space,
// so barycentric weights are the same in both; a vertex made by clipping carries the weights
// of the point it stands for relative to the ORIGINAL triangle, so the Hit still names that
// triangle and blends its three vertices' varyings.
struct ClipVertex {
  glm::dvec4 p_clip{0.0};   // homogeneous clip coordinates (gl_Position), in double
  glm::dvec3 weights{0.0};  // barycentric weights of the original vertices 0, 1, 2
};

struct ClipTriangle {
  TriangleRef ref;
  std::array<ClipVertex, 3> v;  // in the mesh's winding order
  bool front_facing = true;     // the shared facing (vertex stage), as the ray caster uses it
};

// Fetches the triangle's three clip-space vertices (weights (1,0,0), (0,1,0), (0,0,1)).
ClipTriangle assemble(const Frame& frame, TriangleRef ref);

// --cull back: OpenGL's glCullFace(GL_BACK) drops back faces here, before clipping. The facing
// is the one the vertex stage computed for both renderers (ShadedObject::triangles), not a
// second computation from window coordinates, so the two renderers cannot disagree about it.
bool is_culled(const Frame& frame, TriangleRef ref);

}  // namespace rayster::raster
