// shapes.cpp: the built-in shapes, tessellated once so both renderers see the same triangles.
//
// Conventions shared by every generator (docs/shapes.md says the same for readers):
// - Around the y axis the angle phi = 2 pi j / slices starts at -z (the back, where the texture
//   seam is, out of sight of the default camera) and turns so that at the front (+z) it moves
//   toward +x: direction (x, z) = (-sin phi, -cos phi). s = j / slices grows to the right seen
//   from outside, t grows upward, so no texture is mirrored.
// - A grid quad is named as seen from outside with s to the right and t up: bottom-left (bl),
//   bottom-right (br), top-right (tr), top-left (tl). It is split along the bl-tr diagonal into
//   (bl, br, tr) then (bl, tr, tl): counter-clockwise seen from outside. Where a quad's edge is
//   a single point (sphere poles, cone apex) only the one non-degenerate triangle is made.
// - Watertight by position: every position that two parts share (a seam, a pole, a rim, a
//   cube edge) comes from one table entry computed once, so the copies are bit-identical.
// - Sharp edges (cube edges, cylinder and cone rims) have one vertex per side, each with that
//   side's normal; smooth parts share one unit normal per vertex.
#include "common/shapes.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "common/error.h"
#include "common/teapot.h"

namespace rayster {

namespace {

constexpr double kPi = 3.14159265358979323846;

// More triangles than this is almost certainly a typo in a scene file, and would run out of
// memory long before anything was rendered.
constexpr std::int64_t kMaxTriangles = std::int64_t(32) << 20;
static_assert(3 * kMaxTriangles <= std::int64_t(kMaxVertices),
              "a generated mesh is never too large");

// --- Tables of shared values ------------------------------------------------------------------

// cos and sin rounded once, with values within rounding of 0 or +-1 made exact (so that e.g. a
// quarter turn gives x = 0, not 6e-17) and -0 made +0 (so positions compare and hash simply).
struct CosSin {
  float c, s;
};
float snap(double x) {
  if (std::abs(x) < 1e-12) return 0.0f;
  if (std::abs(x - 1.0) < 1e-15) return 1.0f;
  if (std::abs(x + 1.0) < 1e-15) return -1.0f;
  return float(x);
}
CosSin cos_sin(double angle) {
  return {snap(std::cos(angle)), snap(std::sin(angle))};
}

// Directions around the y axis, j = 0 .. slices; entry `slices` is a copy of entry 0, so the
// seam's two columns of vertices have bit-identical positions.
struct Around {
  std::vector<float> x, z;
};
Around around_y(int slices) {
  Around ring;
  ring.x.resize(slices + 1);
  ring.z.resize(slices + 1);
  for (int j = 0; j < slices; ++j) {
    const CosSin cs = cos_sin(2.0 * kPi * j / slices);
    ring.x[j] = cs.s == 0.0f ? 0.0f : -cs.s;
    ring.z[j] = cs.c == 0.0f ? 0.0f : -cs.c;
  }
  ring.x[slices] = ring.x[0];
  ring.z[slices] = ring.z[0];
  return ring;
}

// Evenly spaced values from -half to +half, k = 0 .. count. (2k - count) / count is exact in
// sign, so value[count - k] is exactly -value[k] and the two ends are exactly -half and +half:
// cube faces that meet at an edge read the same numbers from either side.
std::vector<float> symmetric_steps(float half, int count) {
  std::vector<float> value(count + 1);
  for (int k = 0; k <= count; ++k) {
    value[k] = float(double(half) * double(2 * k - count) / double(count)) + 0.0f;
  }
  return value;
}

// --- Building a mesh ----------------------------------------------------------------------------

class MeshBuilder {
 public:
  MeshBuilder(std::int64_t vertices, std::int64_t triangles) {
    mesh_.positions.reserve(std::size_t(vertices));
    mesh_.normals.reserve(std::size_t(vertices));
    mesh_.texcoords.reserve(std::size_t(vertices));
    mesh_.triangles.reserve(std::size_t(triangles));
  }
  unsigned vertex(vec3 p_object, vec3 normal, vec2 st) {
    mesh_.positions.push_back(p_object);
    mesh_.normals.push_back(glm::normalize(normal));
    mesh_.texcoords.push_back(st);
    return unsigned(mesh_.positions.size() - 1);
  }
  void triangle(unsigned a, unsigned b, unsigned c) { mesh_.triangles.push_back(uvec3(a, b, c)); }
  // Counter-clockwise seen from outside: split along bl-tr (see the top of this file).
  void quad(unsigned bl, unsigned br, unsigned tr, unsigned tl) {
    triangle(bl, br, tr);
    triangle(bl, tr, tl);
  }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

// --- Sphere ------------------------------------------------------------------------------------
//
// Rows i = 0 .. stacks from the north pole (+y) to the south pole, theta = pi i / stacks;
// t = 1 - i / stacks, s = j / slices.
// Vertices: `slices` north-pole vertices (one per slice, s = (j + 0.5) / slices, so each pole
// triangle gets its own s), then rows 1 .. stacks-1 with slices + 1 vertices each (the seam
// column j = slices repeats j = 0's position with s = 1), then `slices` south-pole vertices.
// Triangles (primID): stack by stack from north to south, slice j = 0 .. slices-1 in each:
// the north stack one triangle per slice (bl, br, pole), the middle stacks two per quad
// (bl, br, tr), (bl, tr, tl), the south stack one per slice (pole, tr, tl).
// Count: 2 slices (stacks - 1).
Mesh tessellate_sphere(const SphereShape& sphere) {
  const int S = sphere.slices, T = sphere.stacks;
  const float r = sphere.radius;
  const Around ring = around_y(S);
  MeshBuilder mb(std::int64_t(2) * S + std::int64_t(T - 1) * (S + 1),
                 2 * std::int64_t(S) * (T - 1));

  std::vector<CosSin> rows(T + 1);  // (cos theta, sin theta) of row i
  for (int i = 0; i <= T; ++i) rows[i] = cos_sin(kPi * i / T);
  rows[0] = {1.0f, 0.0f};
  rows[T] = {-1.0f, 0.0f};

  const auto pole = [&](float y_sign, float t) {
    std::vector<unsigned> ids(S);
    for (int j = 0; j < S; ++j) {
      ids[j] = mb.vertex(vec3(0.0f, y_sign * r, 0.0f), vec3(0.0f, y_sign, 0.0f),
                         vec2((j + 0.5f) / S, t));
    }
    return ids;
  };
  const std::vector<unsigned> north = pole(1.0f, 1.0f);
  std::vector<std::vector<unsigned>> row_ids(T + 1);
  for (int i = 1; i < T; ++i) {
    const float y = rows[i].c, ring_radius = rows[i].s;
    row_ids[i].resize(S + 1);
    for (int j = 0; j <= S; ++j) {
      const vec3 n(ring_radius * ring.x[j], y, ring_radius * ring.z[j]);
      row_ids[i][j] = mb.vertex(r * n, n, vec2(float(j) / S, 1.0f - float(i) / T));
    }
  }
  const std::vector<unsigned> south = pole(-1.0f, 0.0f);

  for (int i = 0; i < T; ++i) {
    for (int j = 0; j < S; ++j) {
      if (i == 0) {
        mb.triangle(row_ids[1][j], row_ids[1][j + 1], north[j]);
      } else if (i == T - 1) {
        mb.triangle(south[j], row_ids[i][j + 1], row_ids[i][j]);
      } else {
        mb.quad(row_ids[i + 1][j], row_ids[i + 1][j + 1], row_ids[i][j + 1], row_ids[i][j]);
      }
    }
  }
  return mb.take();
}

// --- Cube and plane: square grids ---------------------------------------------------------------

// One face of a cube (or the plane): the outward normal axis and the in-face axes along which s
// and t grow, chosen so that u x v = normal (counter-clockwise, texture not mirrored).
struct Face {
  int n_axis;
  float n_sign;
  int u_axis;
  float u_sign;
  int v_axis;
  float v_sign;
};

// A (divisions + 1)^2 grid of vertices on one face, rows of constant t from bottom to top:
// vertex (i, j) has s = i / divisions, t = j / divisions. Cells row by row (j outer, i inner),
// two triangles each: (bl, br, tr), (bl, tr, tl).
void grid_face(MeshBuilder& mb, const Face& face, const std::vector<float>& steps, float half) {
  const int D = int(steps.size()) - 1;
  vec3 normal(0.0f);
  normal[face.n_axis] = face.n_sign;
  std::vector<unsigned> ids(std::size_t(D + 1) * (D + 1));
  for (int j = 0; j <= D; ++j) {
    for (int i = 0; i <= D; ++i) {
      vec3 p(0.0f);
      p[face.n_axis] = face.n_sign * half;
      p[face.u_axis] = face.u_sign * steps[i] + 0.0f;
      p[face.v_axis] = face.v_sign * steps[j] + 0.0f;
      ids[j * (D + 1) + i] = mb.vertex(p, normal, vec2(float(i) / D, float(j) / D));
    }
  }
  for (int j = 0; j < D; ++j) {
    for (int i = 0; i < D; ++i) {
      const auto at = [&](int ii, int jj) { return ids[jj * (D + 1) + ii]; };
      mb.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

constexpr int X = 0, Y = 1, Z = 2;

// Faces in the order +x, -x, +y, -y, +z, -z (the cube-map order), each a grid_face: seen from
// outside s grows to the right and t up, with the side faces upright and the top face's t
// growing toward -z (the bottom face's toward +z).
// Vertices: face by face, (divisions + 1)^2 each, index face (d+1)^2 + j (d+1) + i.
// Triangles (primID): face by face, 2 divisions^2 each: 12 divisions^2 in all.
Mesh tessellate_cube(const CubeShape& cube) {
  const int D = cube.divisions;
  const float half = cube.size * 0.5f;
  const std::vector<float> steps = symmetric_steps(half, D);
  constexpr Face kFaces[6] = {
      {X, +1, Z, -1, Y, +1}, {X, -1, Z, +1, Y, +1}, {Y, +1, X, +1, Z, -1},
      {Y, -1, X, +1, Z, +1}, {Z, +1, X, +1, Y, +1}, {Z, -1, X, -1, Y, +1},
  };
  MeshBuilder mb(6 * std::int64_t(D + 1) * (D + 1), 12 * std::int64_t(D) * D);
  for (const Face& face : kFaces) grid_face(mb, face, steps, half);
  return mb.take();
}

// The cube's top face at y = 0: normal +y, s along +x, t toward -z (upright seen from above
// with +z toward the viewer). Vertices (i, j) index j (d+1) + i; triangles row by row from
// the +z edge, 2 divisions^2.
// lecture 07: the tile's tessellation (divisions): where the vertices, and so the lit samples, are
Mesh tessellate_plane(const PlaneShape& plane) {
  const int D = plane.divisions;
  const float half = plane.size * 0.5f;
  MeshBuilder mb(std::int64_t(D + 1) * (D + 1), 2 * std::int64_t(D) * D);
  grid_face(mb, {Y, +1, X, +1, Z, -1}, symmetric_steps(half, D), 0.0f);
  return mb.take();
}

// --- Cylinder and cone: surfaces of revolution with flat caps ----------------------------------

// A flat cap: one centre vertex, then `slices` rim vertices (their positions are the side's
// rim positions, their normal the cap's), then one fan triangle per slice, counter-clockwise
// seen from outside. Texture: the disc seen from outside, s along +x, t along -z on top
// (+z on the bottom).
void cap(MeshBuilder& mb, const Around& ring, float radius, float y, bool top) {
  const int S = int(ring.x.size()) - 1;
  const vec3 normal(0.0f, top ? 1.0f : -1.0f, 0.0f);
  const float t_sign = top ? -0.5f : 0.5f;
  const unsigned centre = mb.vertex(vec3(0.0f, y, 0.0f), normal, vec2(0.5f));
  std::vector<unsigned> rim(S);
  for (int j = 0; j < S; ++j) {
    rim[j] = mb.vertex(vec3(radius * ring.x[j], y, radius * ring.z[j]), normal,
                       vec2(0.5f + 0.5f * ring.x[j], 0.5f + t_sign * ring.z[j]));
  }
  for (int j = 0; j < S; ++j) {
    const unsigned a = rim[j], b = rim[(j + 1) % S];
    if (top) {
      mb.triangle(centre, a, b);
    } else {
      mb.triangle(centre, b, a);
    }
  }
}

// y of side row k = 0 .. stacks, from +half down to -half; the ends exactly +-half.
std::vector<float> rows_down(float half, int stacks) {
  std::vector<float> y = symmetric_steps(half, stacks);
  return std::vector<float>(y.rbegin(), y.rend());
}

// Side rows k = 0 .. stacks from the top (y = +height/2, t = 1) to the bottom (t = 0), each with
// slices + 1 vertices (j = slices repeats j = 0 with s = 1), normal (x, 0, z).
// Vertices: the side rows, then (with caps) the top cap (centre, then `slices` rim vertices),
// then the bottom cap the same way.
// Triangles (primID): the side stack by stack from the top, slice j inner, two per quad
// (bl, br, tr), (bl, tr, tl); then the top cap's fan, then the bottom cap's, j = 0 .. slices-1.
// Count: 2 slices stacks, plus 2 slices with caps.
Mesh tessellate_cylinder(const CylinderShape& cylinder) {
  const int S = cylinder.slices, K = cylinder.stacks;
  const float r = cylinder.radius;
  const Around ring = around_y(S);
  const std::vector<float> y = rows_down(cylinder.height * 0.5f, K);
  const std::int64_t cap_vertices = cylinder.caps ? 2 * std::int64_t(S + 1) : 0;
  MeshBuilder mb(std::int64_t(K + 1) * (S + 1) + cap_vertices,
                 2 * std::int64_t(S) * K + (cylinder.caps ? 2 * std::int64_t(S) : 0));

  std::vector<unsigned> ids(std::size_t(K + 1) * (S + 1));
  for (int k = 0; k <= K; ++k) {
    for (int j = 0; j <= S; ++j) {
      ids[k * (S + 1) + j] =
          mb.vertex(vec3(r * ring.x[j], y[k], r * ring.z[j]), vec3(ring.x[j], 0.0f, ring.z[j]),
                    vec2(float(j) / S, 1.0f - float(k) / K));
    }
  }
  const auto at = [&](int k, int j) { return ids[k * (S + 1) + j]; };
  for (int k = 0; k < K; ++k) {
    for (int j = 0; j < S; ++j) mb.quad(at(k + 1, j), at(k + 1, j + 1), at(k, j + 1), at(k, j));
  }
  if (cylinder.caps) {
    cap(mb, ring, r, y[0], true);
    cap(mb, ring, r, y[K], false);
  }
  return mb.take();
}

// Side rows k = 0 .. stacks from the apex (y = +height/2, t = 1) to the base rim (t = 0), ring
// radius r k / stacks. Normals are the true cone normals, normalize(height (x, 0, z) + radius y).
// Vertices: `slices` apex vertices (one per slice, s = (j + 0.5) / slices, normal at the middle
// of the slice: the apex has no one normal), then rows 1 .. stacks with slices + 1 vertices,
// then (with the cap) the base cap: centre, then `slices` rim vertices.
// Triangles (primID): the apex stack one per slice (bl, br, apex), then the other stacks two per
// quad (bl, br, tr), (bl, tr, tl), slice j inner; then the base cap's fan.
// Count: slices (2 stacks - 1), plus slices with the cap.
Mesh tessellate_cone(const ConeShape& cone) {
  const int S = cone.slices, K = cone.stacks;
  const float r = cone.radius, height = cone.height;
  const Around ring = around_y(S);
  const std::vector<float> y = rows_down(height * 0.5f, K);
  MeshBuilder mb(S + std::int64_t(K) * (S + 1) + (cone.cap ? S + 1 : 0),
                 std::int64_t(S) * (2 * K - 1) + (cone.cap ? S : 0));

  const auto side_normal = [&](float x, float z) { return vec3(height * x, r, height * z); };
  std::vector<unsigned> apex(S);
  for (int j = 0; j < S; ++j) {
    const CosSin mid = cos_sin(2.0 * kPi * (j + 0.5) / S);
    apex[j] =
        mb.vertex(vec3(0.0f, y[0], 0.0f), side_normal(-mid.s, -mid.c), vec2((j + 0.5f) / S, 1.0f));
  }
  std::vector<unsigned> ids(std::size_t(K + 1) * (S + 1));
  for (int k = 1; k <= K; ++k) {
    // The base rim (k = stacks) uses r itself, so it matches the cap's rim exactly.
    const float ring_radius = k == K ? r : float(double(r) * k / K);
    for (int j = 0; j <= S; ++j) {
      ids[k * (S + 1) + j] =
          mb.vertex(vec3(ring_radius * ring.x[j], y[k], ring_radius * ring.z[j]),
                    side_normal(ring.x[j], ring.z[j]), vec2(float(j) / S, 1.0f - float(k) / K));
    }
  }
  const auto at = [&](int k, int j) { return ids[k * (S + 1) + j]; };
  for (int j = 0; j < S; ++j) mb.triangle(at(1, j), at(1, j + 1), apex[j]);
  for (int k = 1; k < K; ++k) {
    for (int j = 0; j < S; ++j) mb.quad(at(k + 1, j), at(k + 1, j + 1), at(k, j + 1), at(k, j));
  }
  if (cone.cap) cap(mb, ring, r, y[K], false);
  return mb.take();
}

// --- Torus ---------------------------------------------------------------------------------------
//
// Ring i = 0 .. rings around the y axis (phi as everywhere, s = i / rings), side j = 0 .. sides
// around the tube, theta = 2 pi j / sides from the outer equator over the top (t = j / sides):
// p = (major + minor cos theta) (x, 0, z) + minor sin theta y, normal cos theta (x, 0, z) +
// sin theta y. Both seams repeat their first row and column with s = 1 or t = 1.
// Vertices: (rings + 1) (sides + 1), index i (sides + 1) + j.
// Triangles (primID): ring i outer, side j inner, two per quad (bl, br, tr), (bl, tr, tl) with
// bl = (i, j), br = (i + 1, j), tr = (i + 1, j + 1), tl = (i, j + 1). Count: 2 rings sides.
Mesh tessellate_torus(const TorusShape& torus) {
  const int N = torus.rings, M = torus.sides;
  const float R = torus.major_radius, r = torus.minor_radius;
  const Around ring = around_y(N);
  std::vector<CosSin> tube(M + 1);
  for (int j = 0; j < M; ++j) tube[j] = cos_sin(2.0 * kPi * j / M);
  tube[M] = tube[0];
  MeshBuilder mb(std::int64_t(N + 1) * (M + 1), 2 * std::int64_t(N) * M);

  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= M; ++j) {
      const float distance = R + r * tube[j].c;  // from the y axis
      const vec3 p(distance * ring.x[i], r * tube[j].s, distance * ring.z[i]);
      const vec3 n(tube[j].c * ring.x[i], tube[j].s, tube[j].c * ring.z[i]);
      mb.vertex(p, n, vec2(float(i) / N, float(j) / M));
    }
  }
  const auto at = [M](int i, int j) { return unsigned(i * (M + 1) + j); };
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < M; ++j) mb.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  }
  return mb.take();
}

// --- Parameter checks ---------------------------------------------------------------------------

// The scene loader checks parameters where it can name the JSON path; these checks make
// tessellate() safe on its own: no NaN, no zero-area triangles, no absurd sizes.
void require(bool ok, const std::string& problem) {
  if (!ok) throw InputError("", "", problem);
}
void require_length(float value, const char* shape, const char* name) {
  require(std::isfinite(value) && value > 0.0f,
          fmt::format("{} {} must be a positive number (got {})", shape, name, value));
}
void require_count(int value, int minimum, const char* shape, const char* name) {
  require(value >= minimum,
          fmt::format("{} {} must be at least {} (got {})", shape, name, minimum, value));
}
void require_triangles(std::int64_t triangles, const char* shape) {
  require(triangles <= kMaxTriangles,
          fmt::format("{} would have {} triangles, more than the limit of {}", shape, triangles,
                      kMaxTriangles));
}

// Counts as int64 so that a huge parameter cannot overflow before it is refused.
std::int64_t triangle_count(const ShapeSpec& shape) {
  return std::visit(
      [](const auto& s) -> std::int64_t {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>) {
          return 2 * std::int64_t(s.slices) * (s.stacks - 1);
        } else if constexpr (std::is_same_v<T, CubeShape>) {
          return 12 * std::int64_t(s.divisions) * s.divisions;
        } else if constexpr (std::is_same_v<T, PlaneShape>) {
          return 2 * std::int64_t(s.divisions) * s.divisions;
        } else if constexpr (std::is_same_v<T, CylinderShape>) {
          return 2 * std::int64_t(s.slices) * s.stacks + (s.caps ? 2 * std::int64_t(s.slices) : 0);
        } else if constexpr (std::is_same_v<T, ConeShape>) {
          return std::int64_t(s.slices) * (2 * std::int64_t(s.stacks) - 1) + (s.cap ? s.slices : 0);
        } else if constexpr (std::is_same_v<T, TorusShape>) {
          return 2 * std::int64_t(s.rings) * s.sides;
        } else {
          const std::int64_t n = s.subdivisions;
          return n == 1 ? 52 : kTeapotPatchCount * 2 * n * n - 8 * n;
        }
      },
      shape);
}

void validate(const ShapeSpec& shape) {
  std::visit(
      [](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>) {
          require_length(s.radius, "sphere", "radius");
          require_count(s.slices, 3, "sphere", "slices");
          require_count(s.stacks, 2, "sphere", "stacks");
        } else if constexpr (std::is_same_v<T, CubeShape>) {
          require_length(s.size, "cube", "size");
          require_count(s.divisions, 1, "cube", "divisions");
        } else if constexpr (std::is_same_v<T, PlaneShape>) {
          require_length(s.size, "plane", "size");
          require_count(s.divisions, 1, "plane", "divisions");
        } else if constexpr (std::is_same_v<T, CylinderShape>) {
          require_length(s.radius, "cylinder", "radius");
          require_length(s.height, "cylinder", "height");
          require_count(s.slices, 3, "cylinder", "slices");
          require_count(s.stacks, 1, "cylinder", "stacks");
        } else if constexpr (std::is_same_v<T, ConeShape>) {
          require_length(s.radius, "cone", "radius");
          require_length(s.height, "cone", "height");
          require_count(s.slices, 3, "cone", "slices");
          require_count(s.stacks, 1, "cone", "stacks");
        } else if constexpr (std::is_same_v<T, TorusShape>) {
          require_length(s.major_radius, "torus", "major_radius");
          require_length(s.minor_radius, "torus", "minor_radius");
          // A tube as thick as the ring would meet itself at the axis in zero-area triangles.
          require(s.minor_radius < s.major_radius,
                  fmt::format("torus minor_radius ({}) must be smaller than major_radius ({})",
                              s.minor_radius, s.major_radius));
          require_count(s.rings, 3, "torus", "rings");
          require_count(s.sides, 3, "torus", "sides");
        } else {
          require_length(s.size, "teapot", "size");
          require_count(s.subdivisions, 1, "teapot", "subdivisions");
        }
      },
      shape);
  // The counts are checked first, so the formula sees sane numbers; a count past the limit
  // is refused before any memory is asked for.
  require_triangles(triangle_count(shape), shape_type_name(shape).c_str());
}

}  // namespace

Mesh tessellate(const ShapeSpec& shape) {
  validate(shape);
  return std::visit(
      [](const auto& s) -> Mesh {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>) return tessellate_sphere(s);
        if constexpr (std::is_same_v<T, CubeShape>) return tessellate_cube(s);
        if constexpr (std::is_same_v<T, PlaneShape>) return tessellate_plane(s);
        if constexpr (std::is_same_v<T, CylinderShape>) return tessellate_cylinder(s);
        if constexpr (std::is_same_v<T, ConeShape>) return tessellate_cone(s);
        if constexpr (std::is_same_v<T, TorusShape>) return tessellate_torus(s);
        if constexpr (std::is_same_v<T, TeapotShape>)
          return tessellate_teapot(s.size, s.subdivisions);
      },
      shape);
}

std::string shape_type_name(const ShapeSpec& shape) {
  static constexpr const char* kNames[] = {"sphere", "cube",  "plane", "cylinder",
                                           "cone",   "torus", "teapot"};
  static_assert(std::size(kNames) == std::variant_size_v<ShapeSpec>);
  return kNames[shape.index()];
}

// fmt's "{}" prints a float in the fewest digits that read back as the same float: "1", "0.25".
std::string to_string(const ShapeSpec& shape) {
  const std::string params = std::visit(
      [](const auto& s) -> std::string {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>) {
          return fmt::format("radius={} slices={} stacks={}", s.radius, s.slices, s.stacks);
        } else if constexpr (std::is_same_v<T, CubeShape>) {
          return fmt::format("size={} divisions={}", s.size, s.divisions);
        } else if constexpr (std::is_same_v<T, PlaneShape>) {
          return fmt::format("size={} divisions={}", s.size, s.divisions);
        } else if constexpr (std::is_same_v<T, CylinderShape>) {
          return fmt::format("radius={} height={} slices={} stacks={} caps={}", s.radius, s.height,
                             s.slices, s.stacks, s.caps);
        } else if constexpr (std::is_same_v<T, ConeShape>) {
          return fmt::format("radius={} height={} slices={} stacks={} cap={}", s.radius, s.height,
                             s.slices, s.stacks, s.cap);
        } else if constexpr (std::is_same_v<T, TorusShape>) {
          return fmt::format("major_radius={} minor_radius={} rings={} sides={}", s.major_radius,
                             s.minor_radius, s.rings, s.sides);
        } else {
          return fmt::format("size={} subdivisions={}", s.size, s.subdivisions);
        }
      },
      shape);
  return shape_type_name(shape) + " " + params;
}

// A cylinder without caps or a cone without its base is an open tube, not a closed surface.
bool is_closed(const ShapeSpec& shape) {
  if (const auto* cylinder = std::get_if<CylinderShape>(&shape)) return cylinder->caps;
  if (const auto* cone = std::get_if<ConeShape>(&shape)) return cone->cap;
  return !std::holds_alternative<PlaneShape>(shape) && !std::holds_alternative<TeapotShape>(shape);
}

}  // namespace rayster
