// gl_render.h: what the other subcommands ask of the OpenGL renderer (gl/), so that they
// build without it: `compare --with-gl` renders its third image here. Implemented in
// gl_render.cpp when the build has OSMesa (RAYSTER_HAVE_GL); have_gl() says whether it has.
#pragma once

#include <string>

#include "common/frame.h"
#include "common/framebuffer.h"

namespace rayster::app {

constexpr bool have_gl() {
#ifdef RAYSTER_HAVE_GL
  return true;
#else
  return false;
#endif
}

struct GlRender {
  Framebuffer fb;
  std::string renderer, version;  // GL_RENDERER, GL_VERSION
  int subpixel_bits = 0, depth_bits = 0;
  double seconds = 0.0;  // context, upload and every pass
};

// Renders `frame` with OpenGL (every AOV). Throws InputError when the build has no OpenGL
// (naming `option`) or the scene needs what GL lacks.
GlRender render_with_gl(const Frame& frame, const std::string& option);

}  // namespace rayster::app
