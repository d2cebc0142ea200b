// polygon_checks.h: what the polygon and OBJ tests check about the triangles of one face, for a
// face in the z = 0 plane: the areas, and whether any two triangles overlap.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "common/math.h"

namespace rayster::test {

using Point2 = glm::dvec2;

inline double cross2(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The shoelace area of the polygon (x, y), positive when counter-clockwise.
inline double polygon_area(std::span<const vec3> p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const vec3 a = p[i], b = p[(i + 1) % p.size()];
    twice += double(a.x) * b.y - double(b.x) * a.y;
  }
  return 0.5 * twice;
}

inline std::vector<Point2> counter_clockwise(std::span<const vec3> p, const uvec3& t) {
  std::vector<Point2> q = {{p[t.x].x, p[t.x].y}, {p[t.y].x, p[t.y].y}, {p[t.z].x, p[t.z].y}};
  if (cross2(q[0], q[1], q[2]) < 0.0) std::swap(q[1], q[2]);
  return q;
}

// Area of the intersection of two triangles (Sutherland-Hodgman: one clipped by the other).
inline double overlap_area(std::vector<Point2> subject, const std::vector<Point2>& clip) {
  for (std::size_t e = 0; e < 3 && !subject.empty(); ++e) {
    const Point2 a = clip[e], b = clip[(e + 1) % 3];
    std::vector<Point2> kept;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Point2 p = subject[i], q = subject[(i + 1) % subject.size()];
      const double sp = cross2(a, b, p), sq = cross2(a, b, q);
      if (sp >= 0.0) kept.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) kept.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    subject = std::move(kept);
  }
  double twice = 0.0;
  for (std::size_t i = 0; i < subject.size(); ++i) {
    const Point2 a = subject[i], b = subject[(i + 1) % subject.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(0.5 * twice);
}

// The largest area any two of the triangles share (0 when they only touch).
inline double largest_overlap(std::span<const vec3> p, const std::vector<uvec3>& triangles) {
  std::vector<std::vector<Point2>> tri;
  std::vector<glm::dvec4> box;  // min x, min y, max x, max y
  for (const uvec3& t : triangles) {
    tri.push_back(counter_clockwise(p, t));
    const auto& q = tri.back();
    box.emplace_back(std::min({q[0].x, q[1].x, q[2].x}), std::min({q[0].y, q[1].y, q[2].y}),
                     std::max({q[0].x, q[1].x, q[2].x}), std::max({q[0].y, q[1].y, q[2].y}));
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < tri.size(); ++i) {
    for (std::size_t j = i + 1; j < tri.size(); ++j) {
      if (box[i].z <= box[j].x || box[j].z <= box[i].x || box[i].w <= box[j].y ||
          box[j].w <= box[i].y)
        continue;
      largest = std::max(largest, overlap_area(tri[i], tri[j]));
    }
  }
  return largest;
}

inline double total_area(std::span<const vec3> p, const std::vector<uvec3>& triangles) {
  double sum = 0.0;
  for (const uvec3& t : triangles) {
    sum += std::abs(0.5 * cross2({p[t.x].x, p[t.x].y}, {p[t.y].x, p[t.y].y}, {p[t.z].x, p[t.z].y}));
  }
  return sum;
}

// Every triangle faces `normal` (or has no area): the face's winding is kept.
inline bool every_triangle_winds_with(std::span<const vec3> p, const std::vector<uvec3>& triangles,
                                      vec3 normal) {
  for (const uvec3& t : triangles) {
    const glm::dvec3 n = glm::cross(glm::dvec3(p[t.y] - p[t.x]), glm::dvec3(p[t.z] - p[t.x]));
    if (glm::dot(n, glm::dvec3(normal)) < -1e-12) return false;
  }
  return true;
}

}  // namespace rayster::test
