// framebuffer.h: the per-pixel outputs of a render, DESIGN.md's AOVs, as structure-of-arrays.
//
//   colour R G B A    clamped to [0, 1]; background: the scene's background colour, alpha 0
//   Z                 eye depth; background +infinity
//   objectID, primID  background -1 (kBackground)
//   N.x N.y N.z       shading normal in eye space; background (0, 0, 0)
#pragma once

#include <tbb/cache_aligned_allocator.h>

#include <cstdint>
#include <vector>

#include "common/math.h"

namespace rayster {

// An AOV's pixels, row by row. Cache-line aligned, so that a tile's rows of 16 pixels are
// whole cache lines (store_tile in framebuffer_tile.h writes them without reading them first).
template <class T>
using AovArray = std::vector<T, tbb::cache_aligned_allocator<T>>;

struct Framebuffer {
  int width = 0, height = 0;
  AovArray<vec4> color;
  AovArray<float> z;
  AovArray<std::int32_t> object_id;
  AovArray<std::int32_t> prim_id;
  AovArray<vec3> normal;

  Framebuffer() = default;
  // Cleared to the background (the seed's "Framebuffer[i, j] <- <background color>"). With
  // aovs = false only the colour is kept (all a PNG needs, and all OpenGL's colour buffer
  // holds): the other arrays stay empty and the fragment stage does not write them.
  Framebuffer(int w, int h, vec3 background, bool aovs = true);
  bool has_aovs() const { return z.size() == pixel_count(); }
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  std::size_t pixel_count() const { return std::size_t(width) * height; }
};

}  // namespace rayster
