#include "raster/clip.h"

namespace rayster::raster {

GuardBand guard_band(const Camera& camera) {
  // x_window = (x_ndc + 1) / 2 * width, so kGuardBandPixels beyond the right edge is
  // x_ndc = 1 + 2 * kGuardBandPixels / width (and symmetrically on the left).
  return {1.0 + 2.0 * double(kGuardBandPixels) / camera.width(),
          1.0 + 2.0 * double(kGuardBandPixels) / camera.height()};
}

std::string plane_name(std::uint16_t bit) {
  switch (bit) {
    case kNear:
      return "near";
    case kFar:
      return "far";
    case kGuardLeft:
      return "guard-band left";
    case kGuardRight:
      return "guard-band right";
    case kGuardBottom:
      return "guard-band bottom";
    case kGuardTop:
      return "guard-band top";
    case kViewLeft:
      return "view-volume left";
    case kViewRight:
      return "view-volume right";
    case kViewBottom:
      return "view-volume bottom";
    case kViewTop:
      return "view-volume top";
  }
  return "?";
}

namespace {

// The point where edge (inside -> outside) crosses the plane. Always computed from the inside
// vertex, whichever way the edge runs, so two triangles sharing the edge get the very same
// new vertex (no crack along a clipped shared edge).
ClipVertex intersect(const ClipVertex& in, double d_in, const ClipVertex& out, double d_out) {
  const double t = d_in / (d_in - d_out);
  return {in.p_clip + t * (out.p_clip - in.p_clip), in.weights + t * (out.weights - in.weights)};
}

}  // namespace

// Sutherland-Hodgman: walk the polygon's edges; keep inside vertices, and where an edge
// crosses the plane emit the crossing point.
// lecture 03: clipping, before the divide
ClippedPolygon clip_triangle(const ClipTriangle& triangle, const GuardBand& band) {
  ClippedPolygon poly;
  poly.ref = triangle.ref;
  poly.count = 3;
  poly.outcode_and = 0xFFFF;
  for (int k = 0; k < 3; ++k) {
    poly.v[k] = triangle.v[k];
    const std::uint16_t code = outcode(triangle.v[k].p_clip, band);
    poly.outcode_or |= code;
    poly.outcode_and &= code;
  }
  if (poly.trivially_rejected()) {
    poly.count = 0;
    return poly;
  }
  if (poly.trivially_accepted()) return poly;

  std::array<ClipVertex, kMaxPolygonVertices> next;
  for (std::uint16_t bit = kNear; bit <= kGuardTop; bit = std::uint16_t(bit << 1)) {
    if (!(poly.outcode_or & bit)) continue;
    int n = 0;
    bool cut = false;
    for (int i = 0; i < poly.count; ++i) {
      const ClipVertex& a = poly.v[i];
      const ClipVertex& b = poly.v[(i + 1) % poly.count];
      const double da = plane_distance(a.p_clip, bit, band);
      const double db = plane_distance(b.p_clip, bit, band);
      if (da >= 0.0) next[n++] = a;
      if ((da >= 0.0) != (db >= 0.0)) {
        next[n++] = da >= 0.0 ? intersect(a, da, b, db) : intersect(b, db, a, da);
        cut = true;
      }
      if (da < 0.0) cut = true;
    }
    if (cut) poly.clipped |= bit;
    poly.count = n;
    poly.v = next;
    if (n < 3) {
      poly.count = 0;
      break;
    }
  }
  return poly;
}

}  // namespace rayster::raster
