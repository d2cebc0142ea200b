// clip.h: stage 3, clipping in homogeneous clip space, before the perspective divide
// (docs/conventions.md "Coordinates and camera"; the GL spec's "primitive clipping").
//
// Why before the divide: a point behind the eye has w < 0, and dividing by it would fold it
// onto the wrong side of the image; the warp of space is only defined in front of the eye.
//
// What is clipped, and how (Sutherland-Hodgman on the triangle as a polygon, one plane at a
// time, with each new vertex interpolated linearly in clip space, which is exact because clip
// space is an affine image of object space):
//   near  z >= -w   always: afterwards every vertex has w >= near > 0
//   far   z <=  w   always, so that a surface beyond `far` is absent exactly as for the ray
//                   caster, whose rays stop at tfar = far
//   x, y  |x| <= gx w, |y| <= gy w: a guard band 4096 pixels beyond each image edge, not the
//                   image edge itself. Inside the band the rasterizer needs no clipping: it
//                   only visits pixel centres inside the image, and the band keeps window
//                   coordinates small enough (|x|, |y| < 2^13 + image size) for float to
//                   resolve 1/1000 of a pixel. Only huge triangles close to the eye reach it.
// A triangle with all three vertices outside one plane of the view volume (or of the band) is
// dropped without clipping ("trivially rejected"); one with every vertex inside the near, far
// and band planes passes unchanged ("trivially accepted", the common case).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/camera.h"
#include "raster/assemble.h"

namespace rayster::raster {

// Outcode bits: which side of which plane a clip-space vertex lies on (set = outside).
enum ClipBits : std::uint16_t {
  kNear = 1 << 0,         // z < -w: nearer than the near plane, or behind the eye
  kFar = 1 << 1,          // z > w: beyond the far plane
  kGuardLeft = 1 << 2,    // x < -gx w
  kGuardRight = 1 << 3,   // x > gx w
  kGuardBottom = 1 << 4,  // y < -gy w (NDC y is up)
  kGuardTop = 1 << 5,     // y > gy w
  kViewLeft = 1 << 6,     // x < -w: left of the image (for trivial rejection only)
  kViewRight = 1 << 7,
  kViewBottom = 1 << 8,
  kViewTop = 1 << 9,
};
inline constexpr std::uint16_t kClipPlanes =
    kNear | kFar | kGuardLeft | kGuardRight | kGuardBottom | kGuardTop;
inline constexpr int kClipPlaneCount = 6;  // the planes clip_triangle clips against, in order

// The guard band: x_ndc in [-gx, gx], y_ndc in [-gy, gy].
inline constexpr float kGuardBandPixels = 4096.0f;
struct GuardBand {
  double gx = 1.0, gy = 1.0;
};
GuardBand guard_band(const Camera& camera);

// Signed distance-like value of p to clip plane `bit` (>= 0 inside); any bit of ClipBits.
inline double plane_distance(const glm::dvec4& p, std::uint16_t bit, const GuardBand& band) {
  switch (bit) {
    case kNear:
      return p.z + p.w;
    case kFar:
      return p.w - p.z;
    case kGuardLeft:
      return p.x + band.gx * p.w;
    case kGuardRight:
      return band.gx * p.w - p.x;
    case kGuardBottom:
      return p.y + band.gy * p.w;
    case kGuardTop:
      return band.gy * p.w - p.y;
    case kViewLeft:
      return p.x + p.w;
    case kViewRight:
      return p.w - p.x;
    case kViewBottom:
      return p.y + p.w;
    case kViewTop:
      return p.w - p.y;
  }
  return 0.0;
}
// The planes p is outside of (plane_distance < 0), as ClipBits; the same expressions as
// plane_distance, written out (no switch in the per-vertex loop).
inline std::uint16_t outcode(const glm::dvec4& p, const GuardBand& band) {
  const double gx = band.gx * p.w, gy = band.gy * p.w;
  return std::uint16_t((p.z + p.w < 0.0 ? kNear : 0) | (p.w - p.z < 0.0 ? kFar : 0) |
                       (p.x + gx < 0.0 ? kGuardLeft : 0) | (gx - p.x < 0.0 ? kGuardRight : 0) |
                       (p.y + gy < 0.0 ? kGuardBottom : 0) | (gy - p.y < 0.0 ? kGuardTop : 0) |
                       (p.x + p.w < 0.0 ? kViewLeft : 0) | (p.w - p.x < 0.0 ? kViewRight : 0) |
                       (p.y + p.w < 0.0 ? kViewBottom : 0) | (p.w - p.y < 0.0 ? kViewTop : 0));
}
std::string plane_name(std::uint16_t bit);  // "near", "far", "guard-band left", ...

// Triangle in, convex polygon out (3 + one vertex per plane at most).
inline constexpr int kMaxPolygonVertices = 3 + kClipPlaneCount;
struct ClippedPolygon {
  TriangleRef ref;
  int count = 0;                                  // vertices; 0 when nothing is left
  std::array<ClipVertex, kMaxPolygonVertices> v;  // convex, in the triangle's winding order
  std::uint16_t outcode_or = 0;                   // planes some vertex is outside of
  std::uint16_t outcode_and = 0;                  // planes every vertex is outside of
  std::uint16_t clipped = 0;                      // planes that actually cut the polygon
  bool trivially_accepted() const { return (outcode_or & kClipPlanes) == 0; }
  bool trivially_rejected() const { return outcode_and != 0; }
  // Fan triangulation (0, i + 1, i + 2), i in [0, count - 2): the pieces rasterized.
  int triangle_count() const { return count >= 3 ? count - 2 : 0; }
  std::array<int, 3> fan(int i) const { return {0, i + 1, i + 2}; }
};

ClippedPolygon clip_triangle(const ClipTriangle& triangle, const GuardBand& band);

}  // namespace rayster::raster
