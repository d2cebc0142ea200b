// Tests of ear clipping (common/polygon.h): the triangles of a polygon tile it, none overlaps
// another, they keep its winding, and a convex polygon gives the fan from its first corner.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "common/polygon.h"
#include "tests/polygon_checks.h"

using namespace rayster;
using namespace rayster::test;

namespace {

std::vector<vec3> regular_polygon(int n, float radius = 1.0f) {
  std::vector<vec3> corners;
  for (int i = 0; i < n; ++i) {
    const float phi = 2.0f * float(M_PI) * float(i) / float(n);
    corners.emplace_back(radius * std::cos(phi), radius * std::sin(phi), 0.0f);
  }
  return corners;
}

// The U of tests/data/obj/concave_u.obj: its fan from corner 0 covers the notch.
const std::vector<vec3> kU = {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {2, 3, 0},
                              {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};

std::vector<uvec3> fan(std::size_t n) {
  std::vector<uvec3> t;
  for (unsigned c = 2; c < n; ++c) t.emplace_back(0, c - 1, c);
  return t;
}

}  // namespace

TEST_CASE("a convex polygon is cut into the fan from its first corner", "[polygon]") {
  for (const int n : {3, 4, 5, 12, 100}) {
    const PolygonTriangulation cut = triangulate_polygon(regular_polygon(n));
    CHECK(cut.simple);
    CHECK(cut.triangles == fan(std::size_t(n)));
  }
  CHECK(triangulate_polygon(std::vector<vec3>(2, vec3(0.0f))).triangles.empty());
}

TEST_CASE("a concave polygon whose fan overlaps is tiled by its ear-clipped triangles",
          "[polygon]") {
  // The test is a real one: the fan does overlap (and spills out of the notch).
  CHECK(largest_overlap(kU, fan(kU.size())) > 0.1);
  const PolygonTriangulation cut = triangulate_polygon(kU);
  CHECK(cut.simple);
  REQUIRE(cut.triangles.size() == 6);
  CHECK(largest_overlap(kU, cut.triangles) < 1e-12);
  CHECK(total_area(kU, cut.triangles) == Approx(7.0).epsilon(1e-12));  // the U's area
  CHECK(every_triangle_winds_with(kU, cut.triangles, vec3(0, 0, 1)));
  // The documented order: corner 1 is no ear (corner 4 lies in (0, 1, 2)), corner 2 is, and
  // then its next corners 3 and 4 are, each cut with corner 1 as its previous corner.
  CHECK(cut.triangles[0] == uvec3(1, 2, 3));
  CHECK(cut.triangles[1] == uvec3(1, 3, 4));
  CHECK(cut.triangles[2] == uvec3(1, 4, 5));
}

TEST_CASE("ear clipping keeps the winding of a clockwise polygon", "[polygon]") {
  const std::vector<vec3> reversed(kU.rbegin(), kU.rend());
  const PolygonTriangulation cut = triangulate_polygon(reversed);
  REQUIRE(cut.triangles.size() == 6);
  CHECK(largest_overlap(reversed, cut.triangles) < 1e-12);
  CHECK(every_triangle_winds_with(reversed, cut.triangles, vec3(0, 0, -1)));
}

TEST_CASE("ear clipping works in the plane of a tilted polygon", "[polygon]") {
  const mat4 tilt = glm::rotate(mat4(1.0f), 0.7f, glm::normalize(vec3(1, 2, 0.5f)));
  std::vector<vec3> tilted;
  for (const vec3& p : kU) tilted.push_back(vec3(tilt * vec4(p, 1.0f)));
  const PolygonTriangulation cut = triangulate_polygon(tilted);
  CHECK(cut.triangles == triangulate_polygon(kU).triangles);
}

TEST_CASE("a 1000-corner concave polygon becomes 998 triangles that do not overlap", "[polygon]") {
  std::vector<vec3> flower;
  for (int i = 0; i < 1000; ++i) {
    const double phi = 2.0 * M_PI * i / 1000.0, r = 1.0 + 0.2 * std::sin(12.0 * phi);
    flower.emplace_back(float(r * std::cos(phi)), float(r * std::sin(phi)), 0.0f);
  }
  const PolygonTriangulation cut = triangulate_polygon(flower);
  CHECK(cut.simple);
  REQUIRE(cut.triangles.size() == 998);
  CHECK(largest_overlap(flower, cut.triangles) < 1e-9);
  CHECK(total_area(flower, cut.triangles) == Approx(polygon_area(flower)).epsilon(1e-9));
  CHECK(every_triangle_winds_with(flower, cut.triangles, vec3(0, 0, 1)));
}

TEST_CASE("random star-shaped polygons are tiled without overlaps", "[polygon]") {
  std::mt19937 random(21);
  std::uniform_real_distribution<float> radius(0.2f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 40;
    std::vector<vec3> star;
    for (int i = 0; i < n; ++i) {
      const float phi = 2.0f * float(M_PI) * float(i) / float(n), r = radius(random);
      star.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0f);
    }
    const PolygonTriangulation cut = triangulate_polygon(star);
    INFO("trial " << trial << ", " << n << " corners");
    CHECK(cut.simple);
    REQUIRE(cut.triangles.size() == std::size_t(n - 2));
    CHECK(largest_overlap(star, cut.triangles) < 1e-9);
    CHECK(total_area(star, cut.triangles) == Approx(polygon_area(star)).epsilon(1e-6));
  }
}

TEST_CASE("collinear corners give triangles of no area, never an overlap", "[polygon]") {
  // A square with a corner in the middle of each side.
  const std::vector<vec3> square = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                    {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};
  const PolygonTriangulation cut = triangulate_polygon(square);
  CHECK(cut.simple);
  REQUIRE(cut.triangles.size() == 6);
  CHECK(cut.triangles[0] == uvec3(0, 1, 2));  // no area: an ear
  CHECK(largest_overlap(square, cut.triangles) < 1e-12);
  CHECK(total_area(square, cut.triangles) == Approx(4.0));
}

TEST_CASE("a polygon that crosses itself is cut anyway and reported", "[polygon]") {
  // A bow tie crosses itself at its centre; its two halves cancel, so it has no plane either.
  const std::vector<vec3> bowtie = {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}};
  const PolygonTriangulation cut = triangulate_polygon(bowtie);
  CHECK(cut.triangles.size() == 2);
  CHECK_FALSE(cut.simple);
  const std::vector<vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const PolygonTriangulation flat = triangulate_polygon(line);
  CHECK(flat.triangles == fan(4));  // no area: no plane to cut in, the fan
  CHECK_FALSE(flat.simple);
}
