// context.h: an off-screen OpenGL context (OSMesa, Mesa's software GL: llvmpipe here) that
// renders into memory this object owns. Compatibility profile, so the fixed-function
// pipeline (glLight, glMaterial, glShadeModel) and GLSL 1.20 are both there.
//
// llvmpipe reads LP_NUM_THREADS when its screen is created, which OSMesa does once per
// process, at the first context: set it (set_llvmpipe_threads) before the first GlContext.
#pragma once

#include <string>
#include <vector>

#include "gl/gl_api.h"

namespace rayster::gl {

// What the colour buffer stores.
enum class ColorBuffer {
  Float,  // GL_FLOAT RGBA: colours as the pipeline computed them (clamped, not rounded): AOVs
  Byte,   // GL_UNSIGNED_BYTE RGBA8: an ordinary 8-bit framebuffer (the benchmark)
};

class GlContext {
 public:
  // A current context of width x height with a 24-bit depth buffer. Throws std::runtime_error
  // when OSMesa cannot make one.
  GlContext(int width, int height, ColorBuffer buffer);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  std::string renderer() const { return gl_string(GL_RENDERER); }  // "llvmpipe (LLVM 15...)"
  std::string version() const { return gl_string(GL_VERSION); }    // "4.5 (Compatibility ...)"
  int max_lights() const;                                          // GL_MAX_LIGHTS (8 in Mesa)
  int depth_bits() const;                                          // 24
  int subpixel_bits() const;  // GL_SUBPIXEL_BITS: vertices snap to 1 / 2^bits of a pixel

 private:
  OSMesaContext context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<float> float_pixels_;
  std::vector<unsigned char> byte_pixels_;
};

// Sets LP_NUM_THREADS for llvmpipe (0: leave llvmpipe's default, one per core). Only the
// first context of a process sees it.
void set_llvmpipe_threads(int threads);

}  // namespace rayster::gl
