// mesh.cpp: smooth vertex normals for meshes that come without them.
#include "common/mesh.h"

#include <cmath>

namespace rayster {

// Each triangle adds its unnormalized face normal (v1 - v0) x (v2 - v0) to its three vertices:
// the cross product's length is twice the triangle's area, so big triangles weigh more and
// slivers hardly count. Sums are kept in double so a vertex shared by many small triangles does
// not lose them to rounding. A vertex that only degenerate triangles touch (or none) has no
// direction to take; it gets (0, 0, 1), so no normal is ever NaN.
void compute_smooth_normals(Mesh& mesh) {
  const std::size_t count = mesh.positions.size();
  std::vector<glm::dvec3> sum(count, glm::dvec3(0.0));
  for (const uvec3& tri : mesh.triangles) {
    if (tri.x >= count || tri.y >= count || tri.z >= count) continue;  // not a valid triangle
    const glm::dvec3 p0(mesh.positions[tri.x]);
    const glm::dvec3 p1(mesh.positions[tri.y]);
    const glm::dvec3 p2(mesh.positions[tri.z]);
    const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
    if (!std::isfinite(face.x) || !std::isfinite(face.y) || !std::isfinite(face.z)) continue;
    sum[tri.x] += face;
    sum[tri.y] += face;
    sum[tri.z] += face;
  }

  mesh.normals.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double length = glm::length(sum[i]);
    if (length > 0.0 && std::isfinite(length)) {
      mesh.normals[i] = glm::normalize(vec3(sum[i] / length));
    } else {
      mesh.normals[i] = vec3(0.0f, 0.0f, 1.0f);
    }
  }
}

}  // namespace rayster
