// framebuffer.h: the per-pixel outputs of a render, DESIGN.md's AOVs, as structure-of-arrays.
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

struct Framebuffer {
  int width = 0, height = 0;
  std::vector<vec4> color;
  std::vector<float> z;
  std::vector<std::int32_t> object_id;
  std::vector<std::int32_t> prim_id;
  std::vector<vec3> normal;

  Framebuffer() = default;
  // Cleared to the background (the seed's "Framebuffer[i, j] <- <background color>").
  Framebuffer(int w, int h, vec3 background);
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  std::size_t pixel_count() const { return std::size_t(width) * height; }
};

}  // namespace rayster
