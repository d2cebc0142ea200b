#include "app/gl_render.h"

#include <chrono>

#include "gl/renderer.h"

namespace rayster::app {

GlRender render_with_gl(const Frame& frame, const std::string& /*option*/) {
  const auto t0 = std::chrono::steady_clock::now();
  gl::GlRenderer renderer(frame);
  GlRender out;
  out.fb = renderer.render();
  out.renderer = renderer.info().renderer;
  out.version = renderer.info().version;
  out.subpixel_bits = renderer.info().subpixel_bits;
  out.depth_bits = renderer.info().depth_bits;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace rayster::app
