// mesh.h: an indexed triangle mesh in object space, the one geometry type of Rayster.
//
// Built-in shapes (shapes.h) and OBJ files (obj_loader.h) both end up here, and both
// renderers see exactly these triangles.
#pragma once

#include <cstddef>
#include <vector>

#include "common/math.h"

namespace rayster {

// Vertices one mesh may have (an OBJ file with more is refused): vertex indices are 32-bit, and
// each vertex costs about 150 bytes through the pipeline (positions, normals and texture
// coordinates, then clip position, world position and 16 floats of varyings each frame), so
// 2^27 of them already take some 20 GB.
inline constexpr std::size_t kMaxVertices = std::size_t(1) << 27;

struct Mesh {
  std::vector<vec3> positions;   // object space, one per vertex
  std::vector<vec3> normals;     // object space, unit length, one per vertex
  std::vector<vec2> texcoords;   // (s, t), t = 0 at the bottom of the image; one per vertex
  std::vector<uvec3> triangles;  // vertex indices, counter-clockwise seen from outside

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
};

// Area-weighted smooth vertex normals (for OBJ files without normals).
void compute_smooth_normals(Mesh& mesh);

}  // namespace rayster
