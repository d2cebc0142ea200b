#include "compare/shading_ties.h"

#include <cmath>

namespace rayster::compare {

namespace {

// The hit's point in eye space: its barycentrics on the triangle's corners (the vertex
// stage's v_e).
glm::dvec3 hit_point_eye(const Frame& frame, const Hit& hit) {
  const ShadedObject& o = frame.objects[std::size_t(hit.object)];
  const uvec3& tri = o.indices(std::size_t(hit.prim));
  const double w0 = 1.0 - double(hit.b1) - double(hit.b2);
  return w0 * glm::dvec3(o.varyings[tri[0]].p_eye) +
         double(hit.b1) * glm::dvec3(o.varyings[tri[1]].p_eye) +
         double(hit.b2) * glm::dvec3(o.varyings[tri[2]].p_eye);
}

dvec2 to_image(const Camera& camera, const glm::dvec3& p_eye) {
  const dvec4 c = glm::dmat4(camera.projection()) * dvec4(p_eye, 1.0);
  return dvec2((c.x / c.w + 1.0) * 0.5 * camera.width(), (1.0 - c.y / c.w) * 0.5 * camera.height());
}

}  // namespace

double hit_separation_px(const Frame& frame_a, const Hit& a, const Frame& frame_b, const Hit& b) {
  return glm::length(to_image(frame_a.camera, hit_point_eye(frame_a, a)) -
                     to_image(frame_b.camera, hit_point_eye(frame_b, b)));
}

std::size_t find_shading_ties(Classification& classes, const ColorDifference& diff,
                              const Frame& frame_a, const HitBuffer& hits_a, const Frame& frame_b,
                              const HitBuffer& hits_b, const Tolerances& tol) {
  const auto* d = static_cast<const float*>(diff.per_pixel.localpixels());
  if (!d) return 0;
  std::size_t found = 0;
  for (std::size_t i = 0; i < classes.pixel_count(); ++i) {
    if (classes.detail[i] != Detail::SameTriangle || !(d[i] > tol.max_color_diff)) continue;
    const double s = hit_separation_px(frame_a, hits_a[i], frame_b, hits_b[i]);
    if (!(s <= tol.shading_tie_px)) continue;
    classes.reclassify(i, Detail::ShadingTie);
    classes.distance_px[i] = float(s);
    classes.max_tie_distance_px = std::max(classes.max_tie_distance_px, s);
    ++found;
  }
  return found;
}

}  // namespace rayster::compare
