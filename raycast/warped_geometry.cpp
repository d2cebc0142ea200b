// warped_geometry.cpp: the scene's triangles in NDC, near-clipped before the divide (see
// warped_geometry.h).
#include "raycast/warped_geometry.h"

namespace rayster::raycast {

namespace {

// Signed distance-like value to the near plane z_clip = -w_clip (>= 0: in front of it).
double near_distance(const glm::dvec4& p_clip) {
  return p_clip.z + p_clip.w;
}

// The point where edge (inside -> outside) crosses the near plane. Always computed from the
// inside vertex, whichever way the edge runs, so two triangles that share the edge get the very
// same new vertex (no crack along a clipped shared edge), as in raster/clip.cpp.
WarpClipVertex crossing(const WarpClipVertex& in, double d_in, const WarpClipVertex& out,
                        double d_out) {
  const double t = d_in / (d_in - d_out);
  return {in.p_clip + t * (out.p_clip - in.p_clip), in.weights + t * (out.weights - in.weights)};
}

// lecture 02: the warped caster divides by w
// Seed, "Warping space": the perspective divide, NDC = clip.xyz / clip.w, in double, rounded
// to float once. Every vertex goes through this one function, so a mesh vertex and its copy in
// a clipped piece land on bit-identical NDC positions.
glm::vec3 divide(const glm::dvec4& p_clip) {
  return glm::vec3(glm::dvec3(p_clip) / p_clip.w);
}

}  // namespace

// lecture 02: clip at the near plane before the divide
int clip_near(const std::array<WarpClipVertex, 3>& in, std::array<WarpClipVertex, 4>& out) {
  std::array<double, 3> d;
  for (int k = 0; k < 3; ++k) d[k] = near_distance(in[k].p_clip);
  if (d[0] >= 0.0 && d[1] >= 0.0 && d[2] >= 0.0) {  // trivially accepted: the common case
    for (int k = 0; k < 3; ++k) out[k] = in[k];
    return 3;
  }
  if (d[0] < 0.0 && d[1] < 0.0 && d[2] < 0.0) return 0;  // trivially rejected

  // Sutherland-Hodgman with one plane: walk the edges; keep the inside vertices, and where an
  // edge crosses the plane emit the crossing. One plane turns a triangle into at most a quad.
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] >= 0.0) out[n++] = in[i];
    if ((d[i] >= 0.0) != (d[j] >= 0.0))
      out[n++] =
          d[i] >= 0.0 ? crossing(in[i], d[i], in[j], d[j]) : crossing(in[j], d[j], in[i], d[i]);
  }
  return n;
}

WarpedMesh warp_object(const ShadedObject& object, bool cull_back) {
  const Mesh& mesh = object.object->mesh;
  WarpedMesh warped;
  const std::size_t vertex_count = object.vertex_count();
  warped.p_ndc.reserve(vertex_count + 1);
  warped.w_clip.reserve(vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const glm::dvec4 p_clip(object.p_clip[i]);
    // Only a vertex in front of the eye (w > 0) can be divided; one behind it is only ever
    // used through the clipped pieces of its triangles, never directly.
    warped.p_ndc.push_back(p_clip.w > 0.0 ? divide(p_clip) : glm::vec3(0.0f));
    warped.w_clip.push_back(float(p_clip.w));
  }

  const std::size_t triangle_count = mesh.triangle_count();
  warped.pieces.reserve(triangle_count);
  warped.prim.reserve(triangle_count);
  warped.corners.reserve(triangle_count);
  static const std::array<glm::dvec3, 3> kIdentity{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
                                                   glm::dvec3(0, 0, 1)};
  for (std::size_t prim = 0; prim < triangle_count; ++prim) {
    if (cull_back && !object.triangles[prim].front_facing) {
      ++warped.triangles_culled;
      continue;
    }
    const uvec3& tri = mesh.triangles[prim];
    std::array<WarpClipVertex, 3> in;
    for (int k = 0; k < 3; ++k) in[k] = {glm::dvec4(object.p_clip[tri[k]]), kIdentity[k]};
    std::array<WarpClipVertex, 4> polygon;
    const int n = clip_near(in, polygon);
    if (n == 0) {
      ++warped.triangles_dropped;
      continue;
    }
    const bool whole = n == 3 && polygon[0].weights == kIdentity[0] &&
                       polygon[1].weights == kIdentity[1] && polygon[2].weights == kIdentity[2];
    if (whole) {  // in front of the near plane: the mesh's own vertices, already divided
      ++warped.triangles_kept;
      warped.pieces.push_back(tri);
      warped.prim.push_back(std::int32_t(prim));
      warped.corners.push_back(-1);
      continue;
    }
    // Crossing the near plane: the polygon's vertices are divided and appended, and the
    // polygon becomes a fan of n - 2 pieces, each remembering its corners' original weights.
    ++warped.triangles_clipped;
    const std::uint32_t base = std::uint32_t(warped.p_ndc.size());
    for (int k = 0; k < n; ++k) {
      warped.p_ndc.push_back(divide(polygon[k].p_clip));
      warped.w_clip.push_back(float(polygon[k].p_clip.w));
    }
    for (int f = 0; f + 2 < n; ++f) {
      const int fan[3] = {0, f + 1, f + 2};
      warped.pieces.push_back(uvec3(base + fan[0], base + fan[1], base + fan[2]));
      warped.prim.push_back(std::int32_t(prim));
      warped.corners.push_back(std::int32_t(warped.corner_weights.size()));
      for (int k : fan) warped.corner_weights.push_back(polygon[k].weights);
    }
  }
  warped.p_ndc.push_back(glm::vec3(0.0f));  // padding for Embree's 16-byte vertex loads
  return warped;
}

// lecture 02: NDC barycentrics back to perspective-correct ones
WarpedHitPoint warped_hit_point(const WarpedMesh& mesh, std::uint32_t piece, float u, float v) {
  const uvec3& corner = mesh.pieces[piece];
  // Screen-space (NDC) barycentrics of the piece's corners: what Embree measured on the flat,
  // warped triangle.
  const double s[3] = {1.0 - double(u) - double(v), double(u), double(v)};
  // Perspective correction: s_k / w_k is proportional to the surface's own barycentric weight
  // (1/w interpolates linearly in screen space, the seed's "divide by w"); renormalise.
  double q[3], sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    q[k] = s[k] / double(mesh.w_clip[corner[k]]);
    sum += q[k];
  }
  WarpedHitPoint hit;
  hit.prim = mesh.prim[piece];
  hit.depth = 1.0 / sum;  // w, interpolated perspective-correctly, is the eye depth
  const double lambda[3] = {q[0] / sum, q[1] / sum, q[2] / sum};
  const std::int32_t c = mesh.corners[piece];
  if (c < 0) {  // the piece is the original triangle
    hit.b1 = lambda[1];
    hit.b2 = lambda[2];
  } else {  // a piece of a clipped triangle: its corners' weights in the original triangle
    const glm::dvec3 w = lambda[0] * mesh.corner_weights[std::size_t(c)] +
                         lambda[1] * mesh.corner_weights[std::size_t(c) + 1] +
                         lambda[2] * mesh.corner_weights[std::size_t(c) + 2];
    hit.b1 = w.y;
    hit.b2 = w.z;
  }
  return hit;
}

}  // namespace rayster::raycast
