// shader_program.cpp: what every shader program shares (seed: "Programmable pipeline"): the
// fixed-function vertex transform, facing, GL_MODULATE texturing, and the dispatch on the mode.
#include "common/shader_program.h"

#include <cmath>

#include "common/flat.h"
#include "common/gouraud.h"
#include "common/phong.h"

namespace rayster {

vec3 normalize_or_zero(vec3 n) {
  const float len2 = glm::dot(n, n);
  return len2 > 0.0f ? n * (1.0f / std::sqrt(len2)) : vec3(0.0f);
}

// v_e <- model_view * v; n_e <- normalize(normal_matrix * n) (GL_NORMALIZE: the inverse
// transpose keeps n perpendicular to the surface under non-uniform scale, but not unit);
// gl_Position <- projection * v_e ("v_i <- project v to image", up to the divide).
VertexOut transform_vertex(const VertexIn& in, const Uniforms& u) {
  const vec4 p_eye = u.model_view * vec4(in.position, 1.0f);
  VertexOut out;
  out.p_clip = u.projection * p_eye;
  out.varyings.p_eye = vec3(p_eye);  // model_view is affine: w stays 1
  out.varyings.n_eye = normalize_or_zero(u.normal_matrix * in.normal);
  out.varyings.uv = in.texcoord;
  return out;
}

// glFrontFace(GL_CCW): counter-clockwise in window coordinates (y up) is front. In eye space
// that is a face normal (v1 - v0) x (v2 - v0) pointing back towards the eye, i.e. against
// the line of sight P_eye = v0 (which also holds off-axis, where n.z alone would mislead).
bool is_front_facing(vec3 p0_eye, vec3 p1_eye, vec3 p2_eye) {
  return glm::dot(glm::cross(p1_eye - p0_eye, p2_eye - p0_eye), p0_eye) < 0.0f;
}

// GL_MODULATE: C = C_f * C_t and A = A_f * A_t, the texel read with the material's filter.
vec4 modulate_texture(vec4 color, const Material& m, vec2 uv) {
  if (!m.texture) return color;
  return color * m.texture->sample(uv, m.texture_filter);
}

VertexOut run_vertex_shader(ShadingMode mode, const VertexIn& in, const Uniforms& u) {
  switch (mode) {
    case ShadingMode::Flat:
      return flat::vertex_shader(in, u);
    case ShadingMode::Gouraud:
      return gouraud::vertex_shader(in, u);
    case ShadingMode::Phong:
      return phong::vertex_shader(in, u);
  }
  return phong::vertex_shader(in, u);  // not reached: every mode is handled above
}

TriangleOut facing_only(const VertexOut& a, const VertexOut& b, const VertexOut& c) {
  TriangleOut out;
  out.front_facing = is_front_facing(a.varyings.p_eye, b.varyings.p_eye, c.varyings.p_eye);
  return out;
}

TriangleOut run_triangle_stage(ShadingMode mode, const VertexOut& a, const VertexOut& b,
                               const VertexOut& c, const Uniforms& u) {
  switch (mode) {
    case ShadingMode::Flat:
      return flat::triangle_stage(a, b, c, u);
    case ShadingMode::Gouraud:
      return gouraud::triangle_stage(a, b, c, u);
    case ShadingMode::Phong:
      return phong::triangle_stage(a, b, c, u);
  }
  return phong::triangle_stage(a, b, c, u);  // not reached
}

FragmentOut run_fragment_shader(ShadingMode mode, const FragmentIn& in, const Uniforms& u) {
  switch (mode) {
    case ShadingMode::Flat:
      return flat::fragment_shader(in, u);
    case ShadingMode::Gouraud:
      return gouraud::fragment_shader(in, u);
    case ShadingMode::Phong:
      return phong::fragment_shader(in, u);
  }
  return phong::fragment_shader(in, u);  // not reached
}

}  // namespace rayster
