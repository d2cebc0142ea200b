// texture.cpp: reading a texture image and sampling it as OpenGL does with GL_REPEAT and
// GL_NEAREST / GL_LINEAR (seed: "Texture mapping and the z-buffer").
//
// Colour values are taken as stored (8-bit values / 255, 16-bit / 65535, float as is): Rayster
// treats texture values as linear, like fixed-function OpenGL without sRGB textures, so a
// texel of 128 modulates by 0.502 whatever colour space the file declares.
#include "common/texture.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/error.h"
#include "common/input_file.h"

namespace rayster {

namespace {

// i mod n in [0, n), negatives included: GL_REPEAT on texel indices.
inline int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

// GL_REPEAT on a coordinate: its fractional part, s - floor(s), in [0, 1] (1 only by rounding
// for tiny negatives, which wrap() then folds back). Non-finite coordinates read texel 0.
inline float repeat(float s) {
  return std::isfinite(s) ? s - std::floor(s) : 0.0f;
}

}  // namespace

std::shared_ptr<const Texture> Texture::load(const std::string& path) {
  require_regular_file(path, "the texture image", kMaxTextureFileBytes);
  // PNG and TIFF store colour unassociated with alpha; OpenImageIO would premultiply it on
  // read. GL_MODULATE wants the values as stored, so ask it not to.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    throw InputError(path, "", "cannot read the texture image: " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, channels = spec.nchannels;
  if (w <= 0 || h <= 0 || channels <= 0) {
    throw InputError(path, "", "the texture image is empty");
  }
  if (spec.depth > 1) {
    throw InputError(path, "", "the texture image is a volume (depth > 1), not a 2D image");
  }

  std::vector<float> pixels(std::size_t(w) * std::size_t(h) * std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    throw InputError(path, "", "cannot read the texture image: " + in->geterror());
  }
  in->close();

  // To RGBA: 1 channel is grey, 2 are grey and alpha, 3 are RGB (alpha 1), 4 or more RGBA.
  // Files are stored top row first; texels_ bottom row first (t = 0 is the bottom row).
  std::vector<vec4> texels(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y) {
    const int j = h - 1 - y;
    for (int x = 0; x < w; ++x) {
      const float* p =
          &pixels[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(channels)];
      vec4 c;
      switch (channels) {
        case 1:
          c = vec4(p[0], p[0], p[0], 1.0f);
          break;
        case 2:
          c = vec4(p[0], p[0], p[0], p[1]);
          break;
        case 3:
          c = vec4(p[0], p[1], p[2], 1.0f);
          break;
        default:
          c = vec4(p[0], p[1], p[2], p[3]);
          break;
      }
      texels[std::size_t(j) * std::size_t(w) + std::size_t(x)] = c;
    }
  }
  return std::make_shared<const Texture>(w, h, std::move(texels), path);
}

Texture::Texture(int width, int height, std::vector<vec4> texels, std::string name)
    : width_(width), height_(height), texels_(std::move(texels)), name_(std::move(name)) {
  if (width_ <= 0 || height_ <= 0 || texels_.size() != std::size_t(width_) * std::size_t(height_)) {
    throw std::invalid_argument("Texture: " + std::to_string(texels_.size()) + " texels for a " +
                                std::to_string(width_) + " x " + std::to_string(height_) +
                                " image");
  }
}

// lecture 09: the texture lookup (GL_REPEAT, nearest or bilinear)
vec4 Texture::sample(vec2 st, TextureFilter filter) const {
  const float s = repeat(st.x), t = repeat(st.y);
  if (filter == TextureFilter::Nearest) {
    // GL_NEAREST: the texel whose square [i, i + 1) / W contains s.
    const int i = wrap(int(std::floor(s * float(width_))), width_);
    const int j = wrap(int(std::floor(t * float(height_))), height_);
    return texel(i, j);
  }
  // GL_LINEAR: texel centres sit at (i + 0.5) / W, so in texel units u = s W - 0.5 lies between
  // centres i0 = floor(u) and i0 + 1 with weight a = u - i0 on the second; neighbours past
  // either edge wrap around (GL_REPEAT).
  const float u = s * float(width_) - 0.5f, v = t * float(height_) - 0.5f;
  const float fi = std::floor(u), fj = std::floor(v);
  const float a = u - fi, b = v - fj;
  const int i0 = wrap(int(fi), width_), i1 = wrap(int(fi) + 1, width_);
  const int j0 = wrap(int(fj), height_), j1 = wrap(int(fj) + 1, height_);
  return (1.0f - a) * (1.0f - b) * texel(i0, j0) + a * (1.0f - b) * texel(i1, j0) +
         (1.0f - a) * b * texel(i0, j1) + a * b * texel(i1, j1);
}

}  // namespace rayster
