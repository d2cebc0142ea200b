// polygon.cpp: ear clipping (polygon.h). The polygon is projected onto the plane perpendicular
// to its Newell normal, in double precision, with the axes chosen so that it runs
// counter-clockwise there; a corner is convex when it turns left, and an ear is a convex corner
// whose triangle holds no other corner. Only reflex corners can lie in a candidate ear of a
// simple polygon, so only they are tested.
#include "common/polygon.h"

#include <cmath>
#include <cstdint>

namespace rayster {

namespace {

using Point = glm::dvec2;

// Twice the signed area of (a, b, c): > 0 when the path a -> b -> c turns left.
double turn(Point a, Point b, Point c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// p inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool in_closed_triangle(Point p, Point a, Point b, Point c) {
  return turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
}

}  // namespace

PolygonTriangulation triangulate_polygon(std::span<const vec3> corners) {
  PolygonTriangulation out;
  const std::uint32_t n = std::uint32_t(corners.size());
  if (n < 3) return out;
  out.triangles.reserve(n - 2);
  const auto fan = [&] {
    for (std::uint32_t c = 2; c < n; ++c) out.triangles.emplace_back(0, c - 1, c);
  };
  if (n == 3) {
    fan();
    return out;
  }

  // The Newell normal: its direction is the one the polygon winds counter-clockwise around,
  // its length twice the polygon's area (for a planar one).
  glm::dvec3 normal(0.0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::dvec3 a(corners[i]), b(corners[(i + 1) % n]);
    normal +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(normal);
  if (!(length > 0.0) || !std::isfinite(length)) {  // no area: any triangles will do
    out.simple = false;
    fan();
    return out;
  }
  normal /= length;
  // u, v with u x v = normal: the polygon is counter-clockwise in (u, v).
  const glm::dvec3 helper =
      std::abs(normal.x) < 0.5 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, normal));
  const glm::dvec3 v = glm::cross(normal, u);
  std::vector<Point> p(n);
  const glm::dvec3 origin(corners[0]);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::dvec3 d = glm::dvec3(corners[i]) - origin;
    p[i] = Point(glm::dot(d, u), glm::dot(d, v));
  }

  // The remaining polygon as a ring; reflex (or straight) corners in a list, checked lazily.
  std::vector<std::uint32_t> prev(n), next(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<char> removed(n, 0), reflex(n, 0);
  std::vector<std::uint32_t> reflex_list;
  const auto corner_turn = [&](std::uint32_t i) { return turn(p[prev[i]], p[i], p[next[i]]); };
  for (std::uint32_t i = 0; i < n; ++i) {
    reflex[i] = corner_turn(i) <= 0.0;
    if (reflex[i]) reflex_list.push_back(i);
  }

  const auto is_ear = [&](std::uint32_t tip) {
    const double t = corner_turn(tip);
    if (t < 0.0) return false;
    if (t == 0.0) return true;  // no area: cutting it off changes nothing that is drawn
    const std::uint32_t a = prev[tip], c = next[tip];
    for (std::size_t k = 0; k < reflex_list.size();) {
      const std::uint32_t r = reflex_list[k];
      if (removed[r] || !reflex[r]) {  // no longer in the list's business
        reflex_list[k] = reflex_list.back();
        reflex_list.pop_back();
        continue;
      }
      ++k;
      if (r == a || r == tip || r == c) continue;
      // A corner repeated at a triangle corner's position (a bridge to a hole) does not block.
      if (p[r] == p[a] || p[r] == p[tip] || p[r] == p[c]) continue;
      if (in_closed_triangle(p[r], p[a], p[tip], p[c])) return false;
    }
    return true;
  };
  const auto cut = [&](std::uint32_t tip) {
    const std::uint32_t a = prev[tip], c = next[tip];
    out.triangles.emplace_back(a, tip, c);
    removed[tip] = 1;
    next[a] = c;
    prev[c] = a;
    // Cutting an ear can only make its neighbours convex, never reflex, in a simple polygon;
    // in one that is not, a neighbour may turn reflex and rejoin the list.
    for (const std::uint32_t i : {a, c}) {
      const bool was = reflex[i];
      reflex[i] = corner_turn(i) <= 0.0;
      if (reflex[i] && !was) reflex_list.push_back(i);
    }
    return c;
  };

  std::uint32_t remaining = n, tip = 1, misses = 0;
  while (remaining > 3) {
    if (is_ear(tip)) {
      tip = cut(tip);
      --remaining;
      misses = 0;
    } else if (++misses < remaining) {
      tip = next[tip];
    } else {  // a whole turn without an ear: not a simple polygon; cut a convex corner anyway
      out.simple = false;
      std::uint32_t chosen = tip;
      for (std::uint32_t k = 0, i = tip; k < remaining; ++k, i = next[i]) {
        if (corner_turn(i) > 0.0) {
          chosen = i;
          break;
        }
      }
      tip = cut(chosen);
      --remaining;
      misses = 0;
    }
  }
  out.triangles.emplace_back(prev[tip], tip, next[tip]);
  return out;
}

}  // namespace rayster
