// textures.h: a common Texture as a GL texture object, texel for texel: RGBA32F (the float
// values common samples, no 8-bit rounding), rows bottom first (t = 0 is the bottom row in
// both), GL_REPEAT, GL_NEAREST or GL_LINEAR without mipmaps (common has no mipmaps), and
// GL_MODULATE, docs/conventions.md's "Textures modulate the lit colour".
#pragma once

#include <map>
#include <memory>

#include "common/material.h"
#include "gl/gl_api.h"

namespace rayster::gl {

class Textures {
 public:
  Textures() = default;
  ~Textures();
  Textures(const Textures&) = delete;
  Textures& operator=(const Textures&) = delete;

  // Binds the material's texture (uploaded on first use) and enables GL_TEXTURE_2D with
  // GL_MODULATE, or disables texturing when it has none. Returns whether it has one.
  bool bind(const Material& m);

 private:
  std::map<std::pair<const Texture*, TextureFilter>, GLuint> ids_;
};

}  // namespace rayster::gl
