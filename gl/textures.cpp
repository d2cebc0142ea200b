#include "gl/textures.h"

#include <vector>

namespace rayster::gl {

namespace {

GLuint upload(const Texture& t, TextureFilter filter) {
  std::vector<vec4> texels(std::size_t(t.width()) * std::size_t(t.height()));
  for (int j = 0; j < t.height(); ++j)
    for (int i = 0; i < t.width(); ++i)
      texels[std::size_t(j) * std::size_t(t.width()) + std::size_t(i)] = t.texel(i, j);
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, t.width(), t.height(), 0, GL_RGBA, GL_FLOAT,
               texels.data());
  const GLint f = filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);  // no mipmaps: complete without them
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return id;
}

}  // namespace

Textures::~Textures() {
  for (const auto& [key, id] : ids_) glDeleteTextures(1, &id);
}

bool Textures::bind(const Material& m) {
  if (!m.texture) {
    glDisable(GL_TEXTURE_2D);
    return false;
  }
  const auto key = std::make_pair(m.texture.get(), m.texture_filter);
  auto it = ids_.find(key);
  if (it == ids_.end()) it = ids_.emplace(key, upload(*m.texture, m.texture_filter)).first;
  glBindTexture(GL_TEXTURE_2D, it->second);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  return true;
}

}  // namespace rayster::gl
