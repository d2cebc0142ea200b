#include "raster/setup.h"

#include <algorithm>
#include <cmath>

namespace rayster::raster {

std::string to_string(FillRule rule) {
  return rule == FillRule::TopLeft ? "top-left" : "inclusive";
}

namespace {

// ceil(v) and floor(v) for v already clamped to [-1, hi]: branch-free, without libm.
inline int ceil_of(double v) {
  const int i = int(v);  // truncation towards zero
  return i + (v > double(i) ? 1 : 0);
}
inline int floor_of(double v) {
  const int i = int(v);
  return i - (v < double(i) ? 1 : 0);
}

}  // namespace

PixelBounds pixel_bounds(const std::array<WindowVertex, 3>& v, int width, int height) {
  const vec3 &p0 = v[0].p_window, &p1 = v[1].p_window, &p2 = v[2].p_window;
  PixelBounds b;
  if (!std::isfinite(p0.x + p1.x + p2.x + p0.y + p1.y + p2.y)) return b;  // empty
  const double x_min = std::min(std::min(p0.x, p1.x), p2.x),
               x_max = std::max(std::max(p0.x, p1.x), p2.x);
  const double y_min = std::min(std::min(p0.y, p1.y), p2.y),
               y_max = std::max(std::max(p0.y, p1.y), p2.y);
  // Centre x + 0.5 in [x_min, x_max]  <=>  x in [ceil(x_min - 0.5), floor(x_max - 0.5)]
  // (exact: a float minus 0.5 is exact in double).
  b.x0 = std::max(0, ceil_of(std::clamp(x_min - kPixelCenter, -1.0, double(width))));
  b.x1 = floor_of(std::clamp(x_max - kPixelCenter, -1.0, double(width - 1)));
  b.y0 = std::max(0, ceil_of(std::clamp(y_min - kPixelCenter, -1.0, double(height))));
  b.y1 = floor_of(std::clamp(y_max - kPixelCenter, -1.0, double(height - 1)));
  return b;
}

namespace {

// The edge from p to q, for a triangle whose signed area has sign `orientation`.
EdgeFunction make_edge(vec2 p, vec2 q, double orientation, FillRule rule) {
  // Canonical order: measure from the endpoint with the smaller (y, x), so that the edge
  // shared with the neighbouring triangle (which runs q -> p) gives the same numbers.
  // (Selects rather than branches: which way an edge runs is data.)
  const bool swapped = q.y < p.y || (q.y == p.y && q.x < p.x);
  const double fx = swapped ? q.x : p.x, fy = swapped ? q.y : p.y;
  const double tx = swapped ? p.x : q.x, ty = swapped ? p.y : q.y;
  // orient(from, to, r) = (to.x - from.x)(r.y - from.y) - (to.y - from.y)(r.x - from.x);
  // orient(p, q, r) = -orient(q, p, r) exactly, so only the sign s below depends on the order.
  const double s = swapped ? -orientation : orientation;
  EdgeFunction e;
  e.x0 = fx;
  e.y0 = fy;
  e.a = -s * (ty - fy);
  e.b = s * (tx - fx);
  e.owns_ties = rule == FillRule::Inclusive || e.is_left() || e.is_top();
  return e;
}

// The plane through (x_k, y_k, f_k), origin at vertex 0 (softpipe's setup, in double).
Plane make_plane(const std::array<glm::dvec2, 3>& p, const std::array<double, 3>& f,
                 double inv_area2) {
  const double dx1 = p[1].x - p[0].x, dy1 = p[1].y - p[0].y;
  const double dx2 = p[2].x - p[0].x, dy2 = p[2].y - p[0].y;
  const double df1 = f[1] - f[0], df2 = f[2] - f[0];
  return {f[0], (df1 * dy2 - df2 * dy1) * inv_area2, (df2 * dx1 - df1 * dx2) * inv_area2};
}

}  // namespace

TriangleSetup setup_triangle(const WindowTriangle& t, FillRule rule, Interpolation interp,
                             int width, int height) {
  TriangleSetup s;
  setup_triangle(t, rule, interp, width, height, s);
  return s;
}

// lecture 05: triangle setup: edge functions and the z plane
void setup_triangle(const WindowTriangle& t, FillRule rule, Interpolation interp, int width,
                    int height, TriangleSetup& s) {
  s.ref = t.ref;
  s.interp = interp;
  std::array<glm::dvec2, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = glm::dvec2(t.v[k].p_window.x, t.v[k].p_window.y);
  s.area2 = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
  s.degenerate = !(s.area2 != 0.0 && std::isfinite(s.area2));
  if (s.degenerate) {
    s.bounds = PixelBounds{};
    return;
  }
  s.bounds = pixel_bounds(t.v, width, height);

  const double orientation = s.area2 > 0.0 ? 1.0 : -1.0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    s.edge[k] = make_edge(vec2(t.v[i].p_window), vec2(t.v[j].p_window), orientation, rule);
  }

  s.ox = p[0].x;
  s.oy = p[0].y;
  std::array<double, 3> z, inv_w, b1, b2;
  for (int k = 0; k < 3; ++k) {
    const WindowVertex& v = t.v[k];
    z[k] = v.p_window.z;
    inv_w[k] = v.inv_w;
    // lecture 09: the weights premultiplied by 1/w (perspective) or left as they are (affine)
    const double scale = interp == Interpolation::Perspective ? double(v.inv_w) : 1.0;
    b1[k] = double(v.weights[1]) * scale;
    b2[k] = double(v.weights[2]) * scale;
  }
  const double inv_area2 = 1.0 / s.area2;
  s.z = make_plane(p, z, inv_area2);
  s.inv_w = make_plane(p, inv_w, inv_area2);
  s.b1 = make_plane(p, b1, inv_area2);
  s.b2 = make_plane(p, b2, inv_area2);
}

PixelPlanes pixel_planes(const TriangleSetup& s) {
  PixelPlanes p;
  for (int k = 0; k < 3; ++k) {
    p.e[k] = s.edge[k].at(kPixelCenter, kPixelCenter);
    p.dedx[k] = s.edge[k].a;
    p.dedy[k] = s.edge[k].b;
    p.owns_ties[k] = s.edge[k].owns_ties;
  }
  p.z = s.at(s.z, kPixelCenter, kPixelCenter);
  p.dzdx = s.z.dx;
  p.dzdy = s.z.dy;
  return p;
}

}  // namespace rayster::raster
