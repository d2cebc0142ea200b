// hit.h: the answer to "which surface is visible at this pixel?", the one thing the two
// renderers compute differently. The ray caster finds it per pixel with Embree; the rasterizer
// per triangle with edge functions and a z-buffer. Everything after it is shared.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace rayster {

inline constexpr std::int32_t kBackground = -1;  // objectID and primID of an empty pixel

struct Hit {
  float depth = std::numeric_limits<float>::infinity();  // eye depth d = -z_eye
  std::int32_t object = kBackground;  // objectID: index in the scene's objects
  std::int32_t prim = kBackground;    // primID: triangle index in the object's mesh
  float b1 = 0.0f;  // barycentric weight of the triangle's vertex 1 (Embree's u)
  float b2 = 0.0f;  // barycentric weight of vertex 2 (Embree's v); vertex 0 gets 1 - b1 - b2

  bool background() const { return object == kBackground; }
};

// One Hit per pixel, row by row from the top (the visibility buffer).
struct HitBuffer {
  int width = 0, height = 0;
  std::vector<Hit> hits;

  HitBuffer() = default;
  HitBuffer(int w, int h) : width(w), height(h), hits(std::size_t(w) * h) {}
  Hit& at(int x, int y) { return hits[std::size_t(y) * width + x]; }
  const Hit& at(int x, int y) const { return hits[std::size_t(y) * width + x]; }
};

}  // namespace rayster
