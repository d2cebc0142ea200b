// Tests of the built-in shapes (common/shapes.h): the properties both renderers rely on.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "common/error.h"
#include "common/shapes.h"
#include "common/teapot.h"

using namespace rayster;

namespace {

// --- Helpers
// --------------------------------------------------------------------------------------

// A position as its bits ("+ 0.0f" folds -0 into +0), so edges are identified by exact position.
using PositionKey = std::array<std::uint32_t, 3>;
PositionKey key(vec3 p) {
  PositionKey k;
  for (int i = 0; i < 3; ++i) {
    const float f = p[i] + 0.0f;
    std::memcpy(&k[i], &f, sizeof f);
  }
  return k;
}

vec3 corner(const Mesh& m, const uvec3& tri, int i) {
  return m.positions[tri[i]];
}
vec3 face_normal(const Mesh& m, const uvec3& tri) {
  return glm::cross(corner(m, tri, 1) - corner(m, tri, 0), corner(m, tri, 2) - corner(m, tri, 0));
}
vec3 centroid(const Mesh& m, const uvec3& tri) {
  return (corner(m, tri, 0) + corner(m, tri, 1) + corner(m, tri, 2)) / 3.0f;
}

// Every directed edge (by position) must occur once and its reverse once: each edge is shared
// by exactly two triangles that run along it in opposite directions.
int bad_edges(const Mesh& m) {
  std::map<std::pair<PositionKey, PositionKey>, int> directed;
  for (const uvec3& tri : m.triangles) {
    for (int i = 0; i < 3; ++i) {
      ++directed[{key(corner(m, tri, i)), key(corner(m, tri, (i + 1) % 3))}];
    }
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
  }
  return bad;
}

struct Bounds {
  vec3 lo{INFINITY}, hi{-INFINITY};
};
Bounds bounds(const Mesh& m) {
  Bounds b;
  for (const vec3& p : m.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

double max_edge_squared(const Mesh& m, const uvec3& tri) {
  double longest = 0.0;
  for (int i = 0; i < 3; ++i) {
    const vec3 e = corner(m, tri, (i + 1) % 3) - corner(m, tri, i);
    longest = std::max(longest, double(glm::dot(e, e)));
  }
  return longest;
}

// A triangle is degenerate when two corners coincide or it is a sliver: twice its area tiny
// next to its longest edge squared.
bool degenerate(const Mesh& m, const uvec3& tri, double ratio = 1e-4) {
  const PositionKey a = key(corner(m, tri, 0)), b = key(corner(m, tri, 1)),
                    c = key(corner(m, tri, 2));
  if (a == b || b == c || c == a) return true;
  return double(glm::length(face_normal(m, tri))) <= ratio * max_edge_squared(m, tri);
}

// Signed area of the triangle in texture space: positive when (s, t) runs counter-clockwise,
// i.e. the texture is not mirrored on a triangle that is counter-clockwise seen from outside.
float texture_area(const Mesh& m, const uvec3& tri) {
  const vec2 a = m.texcoords[tri.x], b = m.texcoords[tri.y], c = m.texcoords[tri.z];
  const vec2 e1 = b - a, e2 = c - a;
  return e1.x * e2.y - e1.y * e2.x;
}

struct Case {
  ShapeSpec shape;
  std::int64_t triangles;  // from the formula documented in shapes.cpp and docs/shapes.md
};

// Closed shapes at their defaults and at a few other parameter values.
std::vector<Case> closed_cases() {
  return {
      {SphereShape{}, 2 * 32 * 15},
      {SphereShape{2.5f, 7, 3}, 2 * 7 * 2},
      {SphereShape{0.5f, 3, 2}, 2 * 3 * 1},
      {SphereShape{1.0f, 100, 51}, 2 * 100 * 50},
      {CubeShape{}, 12},
      {CubeShape{3.0f, 4}, 12 * 16},
      {CubeShape{0.1f, 7}, 12 * 49},
      {CylinderShape{}, 2 * 32 * 1 + 2 * 32},
      {CylinderShape{0.5f, 3.0f, 5, 4, true}, 2 * 5 * 4 + 2 * 5},
      {CylinderShape{2.0f, 0.1f, 3, 1, true}, 2 * 3 + 2 * 3},
      {ConeShape{}, 32 * 1 + 32},
      {ConeShape{2.0f, 0.5f, 5, 3, true}, 5 * 5 + 5},
      {ConeShape{0.3f, 3.0f, 3, 2, true}, 3 * 3 + 3},
      {TorusShape{}, 2 * 32 * 16},
      {TorusShape{2.0f, 0.5f, 7, 5}, 2 * 7 * 5},
      {TorusShape{1.0f, 0.9f, 3, 3}, 2 * 3 * 3},
  };
}

// Every shape, closed or not.
std::vector<Case> all_cases() {
  std::vector<Case> cases = closed_cases();
  cases.push_back({PlaneShape{}, 2});
  cases.push_back({PlaneShape{4.0f, 3}, 18});
  cases.push_back({CylinderShape{1.0f, 2.0f, 8, 2, false}, 2 * 8 * 2});
  cases.push_back({ConeShape{1.0f, 2.0f, 8, 2, false}, 8 * 3});
  cases.push_back({TeapotShape{}, 64 * 64 - 8 * 8});
  cases.push_back({TeapotShape{2.0f, 3}, 64 * 9 - 8 * 3});
  cases.push_back({TeapotShape{1.0f, 1}, 52});  // the spout's tip is flat at n = 1
  return cases;
}

bool is_convex(const ShapeSpec& shape) {
  return !std::holds_alternative<TorusShape>(shape);
}

}  // namespace

// --- Properties of every shape ------------------------------------------------------------------

TEST_CASE("closed built-in shapes are watertight: each edge has two triangles, opposite ways",
          "[shapes]") {
  for (const Case& c : closed_cases()) {
    INFO(to_string(c.shape));
    REQUIRE(is_closed(c.shape));
    CHECK(bad_edges(tessellate(c.shape)) == 0);
  }
}

TEST_CASE("built-in shapes have the triangle counts their documented formulas give", "[shapes]") {
  for (const Case& c : all_cases()) {
    INFO(to_string(c.shape));
    CHECK(std::int64_t(tessellate(c.shape).triangle_count()) == c.triangles);
  }
}

TEST_CASE("convex built-in shapes wind counter-clockwise seen from outside", "[shapes]") {
  for (const Case& c : closed_cases()) {
    if (!is_convex(c.shape)) continue;
    INFO(to_string(c.shape));
    const Mesh m = tessellate(c.shape);
    int inward = 0;
    for (const uvec3& tri : m.triangles) {
      if (!(glm::dot(face_normal(m, tri), centroid(m, tri)) > 0.0f)) ++inward;
    }
    CHECK(inward == 0);
  }
}

TEST_CASE("the torus winds outward from its core circle", "[shapes]") {
  for (const TorusShape torus :
       {TorusShape{}, TorusShape{2.0f, 0.5f, 7, 5}, TorusShape{3.0f, 1.0f, 64, 4}}) {
    INFO(to_string(torus));
    const Mesh m = tessellate(torus);
    int inward = 0;
    for (const uvec3& tri : m.triangles) {
      const vec3 c = centroid(m, tri);
      const vec3 core = torus.major_radius * glm::normalize(vec3(c.x, 0.0f, c.z));
      if (!(glm::dot(face_normal(m, tri), c - core) > 0.0f)) ++inward;
    }
    CHECK(inward == 0);
  }
}

TEST_CASE("built-in shapes have a unit normal and texture coordinates in [0, 1] on every vertex",
          "[shapes]") {
  for (const Case& c : all_cases()) {
    INFO(to_string(c.shape));
    const Mesh m = tessellate(c.shape);
    REQUIRE(m.normals.size() == m.positions.size());
    REQUIRE(m.texcoords.size() == m.positions.size());
    int bad_normals = 0, bad_texcoords = 0;
    for (const vec3& n : m.normals) {
      if (!(std::abs(glm::length(n) - 1.0f) < 1e-5f)) ++bad_normals;
    }
    for (const vec2& st : m.texcoords) {
      if (!(st.x >= 0.0f && st.x <= 1.0f && st.y >= 0.0f && st.y <= 1.0f)) ++bad_texcoords;
    }
    CHECK(bad_normals == 0);
    CHECK(bad_texcoords == 0);
  }
}

TEST_CASE("built-in shapes have no degenerate triangles and no out-of-range indices", "[shapes]") {
  for (const Case& c : all_cases()) {
    INFO(to_string(c.shape));
    const Mesh m = tessellate(c.shape);
    int out_of_range = 0, degenerates = 0;
    for (const uvec3& tri : m.triangles) {
      if (tri.x >= m.vertex_count() || tri.y >= m.vertex_count() || tri.z >= m.vertex_count()) {
        ++out_of_range;
        continue;
      }
      if (degenerate(m, tri, std::holds_alternative<TeapotShape>(c.shape) ? 1e-6 : 1e-4)) {
        ++degenerates;
      }
    }
    CHECK(out_of_range == 0);
    CHECK(degenerates == 0);
  }
}

TEST_CASE("smooth vertex normals agree with the winding of the triangles around them", "[shapes]") {
  for (const Case& c : all_cases()) {
    if (std::holds_alternative<TeapotShape>(c.shape)) continue;  // its own test below
    INFO(to_string(c.shape));
    const Mesh m = tessellate(c.shape);
    int disagree = 0;
    for (const uvec3& tri : m.triangles) {
      for (int i = 0; i < 3; ++i) {
        if (!(glm::dot(face_normal(m, tri), m.normals[tri[i]]) > 0.0f)) ++disagree;
      }
    }
    CHECK(disagree == 0);
  }
}

TEST_CASE("texture coordinates are not mirrored: (s, t) runs counter-clockwise too", "[shapes]") {
  for (const Case& c : all_cases()) {
    if (std::holds_alternative<TeapotShape>(c.shape)) continue;  // its own test below
    INFO(to_string(c.shape));
    const Mesh m = tessellate(c.shape);
    int mirrored = 0;
    for (const uvec3& tri : m.triangles) {
      if (!(texture_area(m, tri) > 0.0f)) ++mirrored;
    }
    CHECK(mirrored == 0);
  }
}

TEST_CASE("tessellation is deterministic", "[shapes]") {
  for (const Case& c : all_cases()) {
    INFO(to_string(c.shape));
    const Mesh a = tessellate(c.shape), b = tessellate(c.shape);
    CHECK(a.positions == b.positions);
    CHECK(a.normals == b.normals);
    CHECK(a.texcoords == b.texcoords);
    CHECK(a.triangles == b.triangles);
  }
}

// --- Shape by shape: positions and bounds
// ---------------------------------------------------------

TEST_CASE("the sphere's vertices lie on it, with the normal along the radius", "[shapes]") {
  for (const SphereShape sphere :
       {SphereShape{}, SphereShape{2.5f, 7, 3}, SphereShape{0.5f, 3, 2}}) {
    INFO(to_string(sphere));
    const Mesh m = tessellate(sphere);
    const float r = sphere.radius;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      REQUIRE(glm::length(m.positions[i]) == Approx(r).epsilon(1e-6));
      REQUIRE(glm::distance(m.normals[i], m.positions[i] / r) < 1e-5f);
    }
    const Bounds b = bounds(m);
    CHECK(b.lo.y == -r);  // the poles, exactly
    CHECK(b.hi.y == r);
    CHECK(b.hi.x <= r);
    CHECK(b.lo.x >= -r);
    CHECK(b.hi.z <= r);
    CHECK(b.lo.z >= -r);
    CHECK(m.vertex_count() ==
          std::size_t(2 * sphere.slices + (sphere.stacks - 1) * (sphere.slices + 1)));
  }
}

TEST_CASE("the cube spans exactly -size/2 .. size/2 on every axis", "[shapes]") {
  for (const CubeShape cube : {CubeShape{}, CubeShape{3.0f, 4}, CubeShape{0.1f, 7}}) {
    INFO(to_string(cube));
    const Mesh m = tessellate(cube);
    const Bounds b = bounds(m);
    const float half = cube.size / 2;
    CHECK(b.lo == vec3(-half));
    CHECK(b.hi == vec3(half));
    // Each face's vertices have that face's axis-aligned normal, and lie on the face.
    const std::size_t per_face = std::size_t(cube.divisions + 1) * (cube.divisions + 1);
    const vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const vec3 n = normals[v / per_face];
      REQUIRE(m.normals[v] == n);
      REQUIRE(glm::dot(m.positions[v], n) == half);
    }
  }
}

TEST_CASE("the plane lies in y = 0 facing +y with 2 divisions^2 triangles", "[shapes]") {
  for (const PlaneShape plane : {PlaneShape{}, PlaneShape{4.0f, 3}, PlaneShape{0.5f, 10}}) {
    INFO(to_string(plane));
    const Mesh m = tessellate(plane);
    CHECK(m.triangle_count() == std::size_t(2 * plane.divisions * plane.divisions));
    CHECK_FALSE(is_closed(plane));
    const float half = plane.size / 2;
    const Bounds b = bounds(m);
    CHECK(b.lo == vec3(-half, 0.0f, -half));
    CHECK(b.hi == vec3(half, 0.0f, half));
    for (const vec3& n : m.normals) REQUIRE(n == vec3(0, 1, 0));
    for (const uvec3& tri : m.triangles) {
      const vec3 fn = face_normal(m, tri);
      REQUIRE(fn.y > 0.0f);
      REQUIRE(fn.x == 0.0f);
      REQUIRE(fn.z == 0.0f);
    }
  }
}

TEST_CASE("the cylinder has its radius and runs from -height/2 to +height/2", "[shapes]") {
  for (const CylinderShape cylinder : {CylinderShape{}, CylinderShape{0.5f, 3.0f, 5, 4, true},
                                       CylinderShape{1.0f, 2.0f, 8, 2, false}}) {
    INFO(to_string(cylinder));
    const Mesh m = tessellate(cylinder);
    const Bounds b = bounds(m);
    CHECK(b.lo.y == -cylinder.height / 2);
    CHECK(b.hi.y == cylinder.height / 2);
    CHECK(b.hi.x <= cylinder.radius);
    CHECK(b.hi.z <= cylinder.radius);
    if (cylinder.slices % 2 == 0) CHECK(b.hi.z == cylinder.radius);  // phi = pi lies on +z
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const vec3 p = m.positions[v];
      const float d = glm::length(vec2(p.x, p.z));
      const bool cap_centre = d == 0.0f;
      if (!cap_centre) REQUIRE(d == Approx(cylinder.radius).epsilon(1e-6));
    }
    CHECK(is_closed(cylinder) == cylinder.caps);
  }
}

TEST_CASE("the cone has its apex at +height/2 and its base of the radius at -height/2",
          "[shapes]") {
  for (const ConeShape cone :
       {ConeShape{}, ConeShape{2.0f, 0.5f, 5, 3, true}, ConeShape{1.0f, 2.0f, 8, 2, false}}) {
    INFO(to_string(cone));
    const Mesh m = tessellate(cone);
    const Bounds b = bounds(m);
    CHECK(b.lo.y == -cone.height / 2);
    CHECK(b.hi.y == cone.height / 2);
    CHECK(b.hi.z <= cone.radius);
    if (cone.slices % 2 == 0) CHECK(b.hi.z == cone.radius);  // phi = pi lies on +z
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const vec3 p = m.positions[v];
      if (p.y == cone.height / 2) REQUIRE((p.x == 0.0f && p.z == 0.0f));  // the apex
      // Every side vertex lies on the cone: radius shrinks linearly toward the apex.
      const float expected = cone.radius * (cone.height / 2 - p.y) / cone.height;
      const float d = glm::length(vec2(p.x, p.z));
      if (d > 0.0f) REQUIRE(d == Approx(expected).epsilon(1e-5));
    }
    CHECK(is_closed(cone) == cone.cap);
  }
}

TEST_CASE("the torus's vertices lie at minor_radius from its core circle", "[shapes]") {
  for (const TorusShape torus : {TorusShape{}, TorusShape{2.0f, 0.5f, 7, 5}}) {
    INFO(to_string(torus));
    const Mesh m = tessellate(torus);
    for (const vec3& p : m.positions) {
      const vec3 core = torus.major_radius * glm::normalize(vec3(p.x, 0.0f, p.z));
      REQUIRE(glm::distance(p, core) == Approx(torus.minor_radius).epsilon(1e-5));
    }
    const Bounds b = bounds(m);
    CHECK(b.hi.y <= torus.minor_radius);
    CHECK(b.lo.y >= -torus.minor_radius);
    CHECK(b.hi.z <= torus.major_radius + torus.minor_radius);
    if (torus.rings % 2 == 0) {
      CHECK(b.hi.z == torus.major_radius + torus.minor_radius);  // outer equator at phi = pi
    }
  }
}

// --- The teapot
// -----------------------------------------------------------------------------------

TEST_CASE("the teapot stands on y = 0, its lid knob at y = size, its body around the y axis",
          "[shapes]") {
  for (const TeapotShape teapot : {TeapotShape{}, TeapotShape{2.0f, 3}, TeapotShape{0.3f, 12}}) {
    INFO(to_string(teapot));
    const Mesh m = tessellate(teapot);
    const Bounds b = bounds(m);
    CHECK(b.lo.y == 0.0f);
    CHECK(b.hi.y == teapot.size);
    CHECK(b.lo.z == Approx(-b.hi.z).margin(1e-6));  // symmetric about the xy plane
    // In the data's units (height 3.15): body radius 2, handle to x = -3, spout tip past 3.4.
    const float unit = teapot.size / kTeapotDataHeight;
    CHECK(b.hi.z == Approx(2.0f * unit).epsilon(1e-5));
    CHECK(b.lo.x == Approx(-3.0f * unit).epsilon(1e-3));
    CHECK(b.hi.x > 3.4f * unit);  // the spout points along +x
    CHECK(b.hi.x < 3.525f * unit);
    CHECK_FALSE(is_closed(teapot));
  }
}

TEST_CASE("the teapot's normals are finite and unit length, even where patches collapse",
          "[shapes]") {
  for (const TeapotShape teapot : {TeapotShape{}, TeapotShape{1.0f, 1}, TeapotShape{1.0f, 16}}) {
    INFO(to_string(teapot));
    const Mesh m = tessellate(teapot);
    for (const vec3& n : m.normals) {
      REQUIRE(std::isfinite(n.x));
      REQUIRE(std::isfinite(n.y));
      REQUIRE(std::isfinite(n.z));
      REQUIRE(std::abs(glm::length(n) - 1.0f) < 1e-5f);
    }
    // The lid knob's top and the bottom's centre are flat: straight up, straight down.
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const vec3 p = m.positions[v];
      if (p == vec3(0.0f, teapot.size, 0.0f)) REQUIRE(m.normals[v].y > 0.9999f);
      if (p == vec3(0.0f)) REQUIRE(m.normals[v].y < -0.9999f);
    }
  }
}

TEST_CASE("the teapot's triangles wind the way its normals point", "[shapes]") {
  for (const TeapotShape teapot : {TeapotShape{}, TeapotShape{1.0f, 2}, TeapotShape{1.0f, 16}}) {
    INFO(to_string(teapot));
    const Mesh m = tessellate(teapot);
    std::size_t agree = 0, mirrored = 0;
    for (const uvec3& tri : m.triangles) {
      const vec3 n = m.normals[tri.x] + m.normals[tri.y] + m.normals[tri.z];
      if (glm::dot(face_normal(m, tri), n) > 0.0f) ++agree;
      if (!(texture_area(m, tri) > 0.0f)) ++mirrored;
    }
    CHECK(agree >= 0.99 * m.triangle_count());
    CHECK(mirrored == 0);
  }
}

// The generalized winding number of the whole pot (sum of solid angles / 4 pi) is about 1 just
// behind a triangle and about 0 just in front of it when the normals point out of the pot.
TEST_CASE("the teapot's normals point out of the pot", "[shapes]") {
  const Mesh m = tessellate(TeapotShape{1.0f, 6});
  const auto winding = [&m](const glm::dvec3& q) {
    double sum = 0.0;
    for (const uvec3& tri : m.triangles) {
      const glm::dvec3 a = glm::dvec3(m.positions[tri.x]) - q;
      const glm::dvec3 b = glm::dvec3(m.positions[tri.y]) - q;
      const glm::dvec3 c = glm::dvec3(m.positions[tri.z]) - q;
      const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
      const double numerator = glm::dot(a, glm::cross(b, c));
      const double denominator =
          la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
      sum += 2.0 * std::atan2(numerator, denominator);
    }
    return sum / (4.0 * 3.14159265358979323846);
  };
  int samples = 0, outward = 0;
  for (std::size_t t = 0; t < m.triangle_count(); t += 7) {
    const uvec3& tri = m.triangles[t];
    const glm::dvec3 c(centroid(m, tri));
    const glm::dvec3 n(glm::normalize(face_normal(m, tri)));
    ++samples;
    if (winding(c + 2e-3 * n) < 0.5 && winding(c - 2e-3 * n) > 0.5) ++outward;
  }
  CHECK(outward >= 0.95 * samples);
}

// Rim, body, lid and bottom are each four copies of one patch turned by quarter turns about the
// axis (the bottom's turning the other way round); the handle and spout patches come in mirrored
// pairs. Checking that the tessellation has these symmetries catches a mistyped control point.
TEST_CASE("the teapot patch data has the symmetries of Newell's teapot", "[shapes]") {
  const int n = 4;
  const Mesh m = tessellate(TeapotShape{1.0f, n});
  const std::size_t per_patch = std::size_t(n + 1) * (n + 1);
  const auto vertex = [&](int patch, int a, int b) {
    return m.positions[patch * per_patch + std::size_t(a) * (n + 1) + b];
  };
  const auto quarter_turn = [](vec3 p, bool bottom) {
    return bottom ? vec3(p.z, p.y, -p.x) : vec3(-p.z, p.y, p.x);
  };
  for (const int first : {0, 4, 8, 20, 24, 28}) {
    for (int k = 1; k < 4; ++k) {
      for (int a = 0; a <= n; ++a) {
        for (int b = 0; b <= n; ++b) {
          vec3 p = vertex(first, a, b);
          for (int turn = 0; turn < k; ++turn) p = quarter_turn(p, first == 28);
          INFO("patch " << first + k << " (" << a << ", " << b << ")");
          REQUIRE(glm::distance(vertex(first + k, a, b), p) < 1e-5f);
        }
      }
    }
  }
  for (const int first : {12, 14, 16, 18}) {
    for (int a = 0; a <= n; ++a) {
      for (int b = 0; b <= n; ++b) {
        const vec3 p = vertex(first, a, n - b);
        INFO("patch " << first + 1 << " (" << a << ", " << b << ")");
        REQUIRE(glm::distance(vertex(first + 1, a, b), vec3(p.x, p.y, -p.z)) < 1e-5f);
      }
    }
  }
}

// --- Names, printing, parameter checks ----------------------------------------------------------

TEST_CASE("shapes print as their scene-file name and parameters", "[shapes]") {
  CHECK(to_string(SphereShape{}) == "sphere radius=1 slices=32 stacks=16");
  CHECK(to_string(CubeShape{}) == "cube size=1 divisions=1");
  CHECK(to_string(PlaneShape{2.5f, 4}) == "plane size=2.5 divisions=4");
  CHECK(to_string(CylinderShape{}) == "cylinder radius=1 height=2 slices=32 stacks=1 caps=true");
  CHECK(to_string(ConeShape{0.5f, 1.0f, 8, 2, false}) ==
        "cone radius=0.5 height=1 slices=8 stacks=2 cap=false");
  CHECK(to_string(TorusShape{}) == "torus major_radius=1 minor_radius=0.25 rings=32 sides=16");
  CHECK(to_string(TeapotShape{}) == "teapot size=1 subdivisions=8");
  CHECK(shape_type_name(TeapotShape{}) == "teapot");
  CHECK(shape_type_name(CylinderShape{}) == "cylinder");
}

TEST_CASE("all shapes but the plane, the teapot and open tubes are closed", "[shapes]") {
  CHECK(is_closed(SphereShape{}));
  CHECK(is_closed(CubeShape{}));
  CHECK(is_closed(CylinderShape{}));
  CHECK(is_closed(ConeShape{}));
  CHECK(is_closed(TorusShape{}));
  CHECK_FALSE(is_closed(PlaneShape{}));
  CHECK_FALSE(is_closed(TeapotShape{}));
  CHECK_FALSE(is_closed(CylinderShape{1.0f, 2.0f, 32, 1, false}));
  CHECK_FALSE(is_closed(ConeShape{1.0f, 2.0f, 32, 1, false}));
}

TEST_CASE("shape parameters out of range are refused with an InputError naming them", "[shapes]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(tessellate(SphereShape{1.0f, 2, 16}),
                    Contains("sphere slices") && Contains("3"));
  CHECK_THROWS_WITH(tessellate(SphereShape{1.0f, 32, 1}), Contains("sphere stacks"));
  CHECK_THROWS_WITH(tessellate(SphereShape{NAN, 32, 16}), Contains("sphere radius"));
  CHECK_THROWS_WITH(tessellate(CubeShape{-1.0f, 1}), Contains("cube size"));
  CHECK_THROWS_WITH(tessellate(PlaneShape{1.0f, 0}), Contains("plane divisions"));
  CHECK_THROWS_WITH(tessellate(CylinderShape{1.0f, INFINITY, 32, 1, true}),
                    Contains("cylinder height"));
  CHECK_THROWS_WITH(tessellate(ConeShape{1.0f, 2.0f, 32, 0, true}), Contains("cone stacks"));
  CHECK_THROWS_WITH(tessellate(TorusShape{1.0f, 1.0f, 32, 16}), Contains("minor_radius"));
  CHECK_THROWS_WITH(tessellate(TeapotShape{1.0f, 0}), Contains("teapot subdivisions"));
  CHECK_THROWS_WITH(tessellate(SphereShape{1.0f, 1000000, 1000000}), Contains("limit"));
  CHECK_THROWS_AS(tessellate(CubeShape{0.0f, 1}), InputError);
}
