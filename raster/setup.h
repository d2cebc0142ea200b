// setup.h: stage 6, triangle setup. Everything the inner loop needs, computed once per
// triangle, in the shape Mesa's softpipe gives it: for each quantity a plane
//
//   value(x, y) = value at an origin + d/dx * (x - x_o) + d/dy * (y - y_o)
//
// so that moving one pixel right adds d/dx and one row down adds d/dy (the seed: "the z value
// can be computed incrementally").
//
//   edge functions  E_k(p) for the edge opposite vertex k, > 0 inside: the coverage test
//   z               window depth, what the z-buffer compares (linear in screen space)
//   1/w             linear in screen space; its reciprocal is the eye depth
//   b1/w, b2/w      the barycentric weights premultiplied by 1/w (perspective-correct
//                   interpolation: divide by the interpolated 1/w), or with --interp affine
//                   the weights themselves, linear in screen space (what the seed warns about)
//
// Coverage exactness. The edge functions are evaluated in double from the float window
// coordinates, with no snapping to a fixed-point grid (which would move edges by up to half a
// subpixel relative to the ray caster's exact pixel-centre rays). Each edge is computed from
// its two endpoints taken in a canonical order (the lower endpoint first), so a triangle and
// its neighbour across a shared edge compute bit-for-bit the same value and only its sign
// differs: the fill rule then gives each centre on the edge to exactly one of them, and no
// rounding can open a crack or cover a pixel twice.
#pragma once

#include <array>

#include "common/render_options.h"
#include "raster/assemble.h"
#include "raster/options.h"
#include "raster/viewport.h"

namespace rayster::raster {

// Pixel centres sit at integer + 0.5 (docs/conventions.md; GL's default, Direct3D 10's too).
inline constexpr double kPixelCenter = 0.5;

// A triangle ready for setup: three window-space vertices (a mesh triangle, or one piece of a
// clipped polygon's fan).
struct WindowTriangle {
  TriangleRef ref;
  std::array<WindowVertex, 3> v;
};

// E(p) = a (p.x - x0) + b (p.y - y0): twice the signed area of (from, to, p), signed so that it
// is positive inside the triangle. (a, b) is the gradient and points into the triangle.
struct EdgeFunction {
  double x0 = 0.0, y0 = 0.0;  // the canonical endpoint the function is measured from
  double a = 0.0, b = 0.0;    // dE/dx, dE/dy
  // The fill rule's decision for a centre exactly on this edge (E == 0). Top-left in image
  // coordinates: a left edge has the interior on its right (a > 0); a top edge is horizontal
  // (a == 0) with the interior below it (b > 0, y grows downwards).
  bool owns_ties = false;
  double at(double px, double py) const { return a * (px - x0) + b * (py - y0); }
  // lecture 05: the fill rule (a pixel centre exactly on an edge)
  bool inside(double e) const { return e > 0.0 || (e == 0.0 && owns_ties); }
  bool is_left() const { return a > 0.0; }
  bool is_top() const { return a == 0.0 && b > 0.0; }
};

// value(x, y) = v0 + dx (x - x_o) + dy (y - y_o), the origin being the setup's.
struct Plane {
  double v0 = 0.0, dx = 0.0, dy = 0.0;
};

// Pixels whose centres lie in the triangle's closed bounding box, clipped to the image
// (inclusive ranges; empty when x0 > x1 or y0 > y1).
struct PixelBounds {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};
PixelBounds pixel_bounds(const std::array<WindowVertex, 3>& v, int width, int height);

struct TriangleSetup {
  TriangleRef ref;
  std::array<EdgeFunction, 3> edge;  // edge k runs from vertex k+1 to k+2, opposite vertex k
  double area2 = 0.0;      // twice the signed area in image coordinates (> 0: clockwise on screen)
  bool degenerate = true;  // zero area (or not finite): no fragments, as in OpenGL
  PixelBounds bounds;
  double ox = 0.0, oy = 0.0;  // the planes' origin: vertex 0's window x, y
  Plane z;                    // window depth in [0, 1]
  Plane inv_w;                // 1 / w
  Plane b1, b2;               // b1/w, b2/w (perspective) or b1, b2 (affine)
  Interpolation interp = Interpolation::Perspective;

  double at(const Plane& p, double px, double py) const {
    return p.v0 + p.dx * (px - ox) + p.dy * (py - oy);
  }
};

TriangleSetup setup_triangle(const WindowTriangle& t, FillRule rule, Interpolation interp,
                             int width, int height);
// The same into an existing object (the inner loop reuses one).
void setup_triangle(const WindowTriangle& t, FillRule rule, Interpolation interp, int width,
                    int height, TriangleSetup& out);

// The planes the z-buffer loop evaluates at every pixel (the three edge functions and z), in
// the one form both the reference loop (reference.cpp) and the fast one (rasterize.cpp) use:
// the value at the image's first pixel centre (0.5, 0.5) and the steps one pixel right and
// one row down, so that at pixel (x, y)
//
//   v(x, y) = (v_origin + y * dv/dy) + x * dv/dx        (plane_at_pixel)
//
// One origin for every triangle: two triangles sharing an edge compute the very same numbers
// for it (negated), and no value depends on how the image is cut into tiles or bins.
struct PixelPlanes {
  std::array<double, 3> e{}, dedx{}, dedy{};  // edge k at the origin; its steps
  std::array<bool, 3> owns_ties{};            // the fill rule's owner of each edge's ties
  double z = 0.0, dzdx = 0.0, dzdy = 0.0;     // window depth at the origin; its steps
};
PixelPlanes pixel_planes(const TriangleSetup& s);

// lecture 05: z computed incrementally (one row down: + dz/dy; one pixel right: + dz/dx)
inline double row_at(double origin, double ddy, int y) {
  return origin + double(y) * ddy;
}
inline double plane_at_pixel(double origin, double ddx, double ddy, int x, int y) {
  return row_at(origin, ddy, y) + double(x) * ddx;
}

}  // namespace rayster::raster
