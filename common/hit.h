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

// One Hit per pixel, row by row from the top (the visibility buffer): of the whole image, or of
// one tile (the renderers find a tile's hits into a small buffer and shade them from there,
// while they are in cache). It covers pixels [x0, x0 + width) x [y0, y0 + height).
struct HitBuffer {
  int width = 0, height = 0;
  int x0 = 0, y0 = 0;  // the pixel of hits[0]: (0, 0) for the whole image
  std::vector<Hit> hits;

  HitBuffer() = default;
  HitBuffer(int w, int h) : width(w), height(h), hits(std::size_t(w) * h) {}
  // Covers the w x h pixels from (x, y) on, keeping the storage; the contents are unspecified.
  void cover(int x, int y, int w, int h) {
    x0 = x, y0 = y, width = w, height = h;
    if (hits.size() < std::size_t(w) * h) hits.resize(std::size_t(w) * h);
  }
  std::size_t index(int x, int y) const { return std::size_t(y - y0) * width + (x - x0); }
  Hit& at(int x, int y) { return hits[index(x, y)]; }
  const Hit& at(int x, int y) const { return hits[index(x, y)]; }
};

}  // namespace rayster
