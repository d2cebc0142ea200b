// renderer.h: a common Frame rendered by real OpenGL (OSMesa: llvmpipe here), the third
// opinion beside the ray caster and the rasterizer (docs/gl.md).
//
// The colour pass is OpenGL's own pipeline, driven only by the scene's fields: the camera's
// matrices (glLoadMatrix), glLight / glMaterial / glLightModel (fixed_function.h),
// GL_LIGHTING + GL_NORMALIZE with GL_SMOOTH (gouraud) or GL_FLAT (flat), or a GLSL program
// with docs/conventions.md's equation (phong); depth test GL_LESS against a buffer cleared to 1;
// textures with GL_MODULATE. The other AOVs are read back from GL as well:
//
//   R G B A     the colour pass (a float colour buffer: GL's values, clamped, not rounded)
//   Z           eye depth reconstructed from the 24-bit depth buffer of the colour pass
//   objectID,   a second pass of the same triangles with lighting, texturing, dithering and
//   primID      blending off, GL_FLAT, each triangle in its own colour (mesh_buffers.h)
//   N           a third pass with a GLSL program writing the interpolated eye-space normal,
//               renormalized (flat: the face normal), into the float colour buffer
//
// Background pixels follow common/framebuffer.h (background colour with alpha 0, Z = +inf,
// IDs -1, N = 0), decided by the ID pass.
#pragma once

#include <memory>
#include <string>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "gl/context.h"

namespace rayster::gl {

struct GlInfo {
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION
  int max_lights = 0, depth_bits = 0, subpixel_bits = 0;
};

class GlRenderer {
 public:
  // Makes the context (frame-sized), uploads every object's buffers and the programs.
  // Throws InputError when the scene needs what GL here lacks (more than GL_MAX_LIGHTS
  // lights), std::runtime_error when OpenGL fails.
  explicit GlRenderer(const Frame& frame, ColorBuffer buffer = ColorBuffer::Float);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  const GlInfo& info() const;
  // Give GL the scene's spot cone on directional lights too (fixed_function.h): GL's own
  // lighting (gouraud, flat) then applies it, as real OpenGL does; the phong program does not.
  void set_spot_on_directional(bool on);
  // One frame of the colour pass (clear, state, every object), finished (glFinish): what
  // the benchmark times.
  void draw();
  // draw(), then every AOV read back (the ID and normal passes included).
  Framebuffer render();
  // After render(): pixels whose depth differed between the colour pass and the ID pass
  // (0 when GL's invariance rules hold, as they must for the IDs to describe the colours).
  std::size_t pass_depth_differences() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// GlRenderer(frame).render() in one call.
Framebuffer render(const Frame& frame);

}  // namespace rayster::gl
