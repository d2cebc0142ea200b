// texture.h: 2D textures for GL_MODULATE texture mapping (seed: "Texture mapping and the
// z-buffer"). Images are read with OpenImageIO; texture coordinate t = 0 is the bottom row of
// the file (OpenGL and OBJ convention); wrap is GL_REPEAT; texel centres sit at (i + 0.5)/size.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/math.h"

namespace rayster {

enum class TextureFilter { Nearest, Bilinear };  // GL_NEAREST, GL_LINEAR

class Texture {
 public:
  // Reads an image file (any format OpenImageIO reads) into linear float RGBA.
  // Throws InputError naming the file when it cannot be read.
  static std::shared_ptr<const Texture> load(const std::string& path);
  // A texture made in memory: `texels` row by row from the *bottom* row (t = 0) up.
  Texture(int width, int height, std::vector<vec4> texels, std::string name = "");

  // The texel colour at (s, t), wrapped with GL_REPEAT.
  vec4 sample(vec2 st, TextureFilter filter) const;

  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& name() const { return name_; }
  // Texel (i, j), j counted from the bottom row; i, j already wrapped into range.
  const vec4& texel(int i, int j) const { return texels_[std::size_t(j) * width_ + i]; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<vec4> texels_;  // bottom row first
  std::string name_;
};

}  // namespace rayster
