// programs.h: the two GLSL programs Rayster's GL renderer uses (GLSL 1.20, reading the
// fixed-function state that glLight / glMaterial set: gl_LightSource, gl_FrontMaterial,
// gl_LightModel; positions through ftransform(), which the GL spec makes invariant with the
// fixed-function transform, so every pass covers the same fragments):
//
//   phong    the seed's "Programmable pipeline: Phong-interpolated normals!": the vertex shader
//            passes n_e and v_e as varyings, the fragment shader normalizes n_e and evaluates
//            docs/conventions.md's lighting equation (the same one common/lighting.cpp writes),
//            clamps, then GL_MODULATE by the texture
//   normals  the N AOV: the interpolated eye-space normal, renormalized, negated on a back
//            face under two_side (as common's gouraud/phong fragment shaders write it)
#pragma once

#include "gl/gl_api.h"

namespace rayster::gl {

class Program {
 public:
  // Compiles and links; throws std::runtime_error with the GLSL log on failure.
  Program(const char* name, const char* vertex_source, const char* fragment_source);
  ~Program();
  Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  void set(const char* uniform, int value) const;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

Program make_phong_program();    // uniforms: light_count, local_viewer, two_side, textured, tex
Program make_normals_program();  // uniforms: two_side

}  // namespace rayster::gl
