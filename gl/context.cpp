#include "gl/context.h"

#include <fmt/core.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rayster::gl {

GlContext::GlContext(int width, int height, ColorBuffer buffer) : width_(width), height_(height) {
  // OSMESA_RGBA, 24-bit depth, no stencil or accumulation buffer, compatibility profile.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw std::runtime_error("OpenGL: OSMesaCreateContextAttribs failed");
  const std::size_t n = std::size_t(width) * std::size_t(height) * 4;
  GLboolean ok = GL_FALSE;
  if (buffer == ColorBuffer::Float) {
    float_pixels_.resize(n);
    ok = OSMesaMakeCurrent(context_, float_pixels_.data(), GL_FLOAT, width, height);
  } else {
    byte_pixels_.resize(n);
    ok = OSMesaMakeCurrent(context_, byte_pixels_.data(), GL_UNSIGNED_BYTE, width, height);
  }
  if (!ok) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error(
        fmt::format("OpenGL: OSMesaMakeCurrent failed for {}x{}", width, height));
  }
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(context_);
}

namespace {
int get_int(GLenum name) {
  GLint v = 0;
  glGetIntegerv(name, &v);
  return v;
}
}  // namespace

int GlContext::max_lights() const {
  return get_int(GL_MAX_LIGHTS);
}
int GlContext::depth_bits() const {
  return get_int(GL_DEPTH_BITS);
}
int GlContext::subpixel_bits() const {
  return get_int(GL_SUBPIXEL_BITS);
}

void set_llvmpipe_threads(int threads) {
  if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
}

}  // namespace rayster::gl
