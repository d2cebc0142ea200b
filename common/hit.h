// hit.h: the answer to "which surface is visible at this pixel?", the one thing the two
// renderers compute differently. The ray caster finds it per pixel with Embree; the rasterizer
// per triangle with edge functions and a z-buffer. Everything after it is shared.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace rayster {

inline constexpr std::int32_t kBackground = -1;  // objectID and primID of an empty pixel

struct Hit {
  float depth = std::numeric_limits<float>::infinity();  // eye depth d = -z_eye
  std::int32_t object = kBackground;                     // objectID: index in the scene's objects
  std::int32_t prim = kBackground;  // primID: triangle index in the object's mesh
  float b1 = 0.0f;                  // barycentric weight of the triangle's vertex 1 (Embree's u)
  float b2 = 0.0f;  // barycentric weight of vertex 2 (Embree's v); vertex 0 gets 1 - b1 - b2

  bool background() const { return object == kBackground; }
};

// One Hit per pixel, row by row from the top (the visibility buffer): of the whole image, or of
// one tile (the renderers find a tile's hits into a small buffer and shade them from there,
// while they are in cache). It covers pixels [x0, x0 + width) x [y0, y0 + height).
//
// Stored as one array per field (structure of arrays), so that a renderer writes, and the
// fragment stage reads, a row of depths or weights as contiguous floats, in vector
// instructions; at() and set() give and take whole Hits.
struct HitBuffer {
  int width = 0, height = 0;
  int x0 = 0, y0 = 0;  // the pixel of element 0: (0, 0) for the whole image
  std::vector<float> depth;
  std::vector<std::int32_t> object, prim;
  std::vector<float> b1, b2;

  HitBuffer() = default;
  // w x h pixels from (0, 0), every one background.
  HitBuffer(int w, int h) : width(w), height(h) { resize(size(), Hit{}); }
  // Covers the w x h pixels from (x, y) on, keeping the storage; the contents are unspecified.
  void cover(int x, int y, int w, int h) {
    x0 = x, y0 = y, width = w, height = h;
    if (depth.size() < size()) resize(size(), Hit{});
  }
  std::size_t size() const { return std::size_t(width) * std::size_t(height); }
  std::size_t index(int x, int y) const { return std::size_t(y - y0) * width + (x - x0); }
  Hit operator[](std::size_t i) const { return {depth[i], object[i], prim[i], b1[i], b2[i]}; }
  Hit at(int x, int y) const { return (*this)[index(x, y)]; }
  void set(std::size_t i, const Hit& h) {
    depth[i] = h.depth, object[i] = h.object, prim[i] = h.prim, b1[i] = h.b1, b2[i] = h.b2;
  }
  void set(int x, int y, const Hit& h) { set(index(x, y), h); }
  // The same pixels with the same hits (the arrays may be longer: cover keeps the storage).
  bool operator==(const HitBuffer& o) const {
    const auto same = [n = size()](const auto& a, const auto& b) {
      return std::equal(a.begin(), a.begin() + std::ptrdiff_t(n), b.begin());
    };
    return width == o.width && height == o.height && x0 == o.x0 && y0 == o.y0 &&
           same(depth, o.depth) && same(object, o.object) && same(prim, o.prim) && same(b1, o.b1) &&
           same(b2, o.b2);
  }

 private:
  // n pixels, all `h`.
  void resize(std::size_t n, const Hit& h) {
    depth.resize(n, h.depth), object.resize(n, h.object), prim.resize(n, h.prim);
    b1.resize(n, h.b1), b2.resize(n, h.b2);
  }
};

}  // namespace rayster
