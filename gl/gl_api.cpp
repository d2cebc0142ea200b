#include "gl/gl_api.h"

#include <fmt/core.h>

#include <stdexcept>

namespace rayster::gl {

void clip_control(GLenum origin, GLenum depth) {
  using ClipControl = void(GLAPIENTRY*)(GLenum, GLenum);
  static const auto fn = reinterpret_cast<ClipControl>(OSMesaGetProcAddress("glClipControl"));
  if (!fn) throw std::runtime_error("OpenGL: this OSMesa has no glClipControl (GL 4.5 needed)");
  fn(origin, depth);
}

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(fmt::format("OpenGL error 0x{:04x} in {}", e, where));
}

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace rayster::gl
