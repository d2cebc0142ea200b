// framebuffer.h: the per-pixel outputs of a render, docs/conventions.md's AOVs, as
// structure-of-arrays.
//
//   colour R G B A    clamped to [0, 1]; background: the scene's background colour, alpha 0
//   Z                 eye depth; background +infinity
//   objectID, primID  background -1 (kBackground)
//   N.x N.y N.z       shading normal in eye space; background (0, 0, 0)
#pragma once

#include <cstdint>
#include <vector>

#include "common/math.h"

namespace rayster {

// Memory for an AOV's pixels: cache-line aligned, so that a tile's rows of 16 pixels are whole
// cache lines (store_tile in framebuffer_tile.h writes them without reading them first); and
// an array of megabytes in 2 MB pages (Linux's transparent huge pages, asked for with madvise),
// so that a tile's stores, a row of every AOV in a different 4 KB page each, do not miss the
// TLB at every row.
void* allocate_aov(std::size_t bytes);
void free_aov(void* p);

template <class T>
struct AovAllocator {
  using value_type = T;
  AovAllocator() = default;
  template <class U>
  AovAllocator(const AovAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_aov(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) { free_aov(p); }
  template <class U>
  bool operator==(const AovAllocator<U>&) const {
    return true;
  }
};

// An AOV's pixels, row by row.
template <class T>
using AovArray = std::vector<T, AovAllocator<T>>;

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
