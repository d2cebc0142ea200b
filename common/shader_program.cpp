// shader_program.cpp: what every shader program shares (seed: "Programmable pipeline"): the
// fixed-function vertex transform, facing, GL_MODULATE texturing, and the dispatch on the mode.
#include "common/shader_program.h"

#include <cmath>

#include "common/flat.h"
#include "common/fragment_batch.h"
#include "common/gouraud.h"
#include "common/phong.h"

namespace rayster {

// v_e <- model_view * v; n_e <- normalize(normal_matrix * n) (GL_NORMALIZE: the inverse
// transpose keeps n perpendicular to the surface under non-uniform scale, but not unit);
// gl_Position <- projection * v_e ("v_i <- project v to image", up to the divide).
// lecture 06: Gouraud step 1, the vertex normal n_e in eye space
// lecture 09: the texture coordinates (s, t) become a varying
// lecture 03: object -> eye -> clip, per vertex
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
// lecture 09: GL_MODULATE, the lit colour times the texel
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

TriangleOut facing_only(const Varyings& a, const Varyings& b, const Varyings& c) {
  TriangleOut out;
  out.front_facing = is_front_facing(a.p_eye, b.p_eye, c.p_eye);
  return out;
}

TriangleOut run_triangle_stage(ShadingMode mode, const Varyings& a, const Varyings& b,
                               const Varyings& c, const Uniforms& u) {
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

VaryingsRead varyings_read(ShadingMode mode, const Uniforms& u, bool normal_aov) {
  switch (mode) {
    case ShadingMode::Flat:
      return flat::varyings_read(u, normal_aov);
    case ShadingMode::Gouraud:
      return gouraud::varyings_read(u, normal_aov);
    case ShadingMode::Phong:
      return phong::varyings_read(u, normal_aov);
  }
  return phong::varyings_read(u, normal_aov);  // not reached
}

void run_vertex_shader(ShadingMode mode, std::span<const VertexIn> in, std::span<VertexOut> out,
                       const Uniforms& u) {
  if (mode == ShadingMode::Gouraud) return gouraud::vertex_shader(in, out, u);
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = run_vertex_shader(mode, in[i], u);
}

void run_fragment_shader(ShadingMode mode, FragmentBatch& batch, const Uniforms& u) {
  switch (mode) {
    case ShadingMode::Flat:
      return flat::fragment_shader(batch, u);
    case ShadingMode::Gouraud:
      return gouraud::fragment_shader(batch, u);
    case ShadingMode::Phong:
      return phong::fragment_shader(batch, u);
  }
}

void normalize_normals(FragmentBatch& f, bool flip_backs) {
  for (int i = 0; i < f.count; ++i) {
    const vec3 N = normalize_or_zero(vec3(f.n_eye[0][i], f.n_eye[1][i], f.n_eye[2][i]));
    const float sign = flip_backs && !f.front[i] ? -1.0f : 1.0f;
    f.out_n[0][i] = sign * N.x;
    f.out_n[1][i] = sign * N.y;
    f.out_n[2][i] = sign * N.z;
  }
}

void modulate_texture(FragmentBatch& f, const Material& m) {
  if (!m.texture) return;
  for (int i = 0; i < f.count; ++i) {
    const vec4 c = modulate_texture(
        vec4(f.out_color[0][i], f.out_color[1][i], f.out_color[2][i], f.out_color[3][i]), m,
        vec2(f.uv[0][i], f.uv[1][i]));
    for (int k = 0; k < 4; ++k) f.out_color[k][i] = c[k];
  }
}

}  // namespace rayster
