#include "compare/gl_agreement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/hit.h"

namespace rayster::compare {

namespace {

bool same_triangle(const Framebuffer& a, const Framebuffer& b, std::size_t i, std::size_t j) {
  return a.object_id[j] == a.object_id[i] && a.prim_id[j] == a.prim_id[i] &&
         b.object_id[j] == a.object_id[i] && b.prim_id[j] == a.prim_id[i];
}

// Every pixel of the 3x3 neighbourhood of (x, y) that lies in the image shows, in both
// images, the triangle a shows at (x, y).
bool interior(const Framebuffer& a, const Framebuffer& b, int x, int y) {
  const std::size_t i = a.index(x, y);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
      if (!same_triangle(a, b, i, a.index(nx, ny))) return false;
    }
  return true;
}

float max_abs_diff(vec4 p, vec4 q) {
  const vec4 d = glm::abs(p - q);
  return std::max(std::max(d.x, d.y), std::max(d.z, d.w));
}

}  // namespace

GlAgreement gl_agreement(const Framebuffer& ours, const Framebuffer& gl) {
  if (ours.width != gl.width || ours.height != gl.height)
    throw std::invalid_argument("gl_agreement: the framebuffers differ in size");
  GlAgreement r;
  r.pixels = ours.pixel_count();
  for (int y = 0; y < ours.height; ++y)
    for (int x = 0; x < ours.width; ++x) {
      const std::size_t i = ours.index(x, y);
      if (ours.object_id[i] != gl.object_id[i] || ours.prim_id[i] != gl.prim_id[i]) continue;
      ++r.same_id;
      if (ours.object_id[i] == kBackground || !interior(ours, gl, x, y)) continue;
      ++r.interior;
      const float d = max_abs_diff(ours.color[i], gl.color[i]);
      // NaN counts as over every bound.
      if (d <= 1.0f / 255.0f) ++r.within_1;
      if (d <= 2.0f / 255.0f) ++r.within_2;
      if (!(d <= r.max_color_diff)) {
        r.max_color_diff = std::isnan(d) ? INFINITY : d;
        r.worst = {x, y};
      }
      const float dz = std::abs(ours.z[i] - gl.z[i]) / std::max(ours.z[i], gl.z[i]);
      r.max_depth_rel = std::max(r.max_depth_rel, dz);
      const vec3 dn = glm::abs(ours.normal[i] - gl.normal[i]);
      r.max_normal_diff = std::max(r.max_normal_diff, std::max(dn.x, std::max(dn.y, dn.z)));
    }
  return r;
}

}  // namespace rayster::compare
