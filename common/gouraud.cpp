// gouraud.cpp: Gouraud interpolation, the seed's "Old pipeline" slide (see gouraud.h): the
// vertex shader lights, the rasterizer or the ray hit blends colours, the fragment shader only
// reads the blend.
#include "common/gouraud.h"

#include "common/fragment_batch.h"
#include "common/lighting_batch.h"

namespace rayster::gouraud {

// Default vertex processing:
//   N <- normalize(n_e)                     (transform_vertex already did: GL_NORMALIZE)
//   L, V <- lighting and viewing directions  (inside shade_opengl, at v_e)
//   c_blinn-phong <- shade with L, V, N, k_d, k_s, n_s; attach it to the vertex as "varying"
//   v_j <- project v to image               (gl_Position, from transform_vertex)
// With two_side the back side gets its own colour, lit with -N (OpenGL lights both sides of
// every vertex and picks one per triangle).
// lecture 06: Gouraud step 2, shade only the vertices
// lecture 07: lit only here, at the vertices: highlights between them are missed
// lecture 08: the old pipeline's default vertex processing
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u) {
  VertexOut out = transform_vertex(in, u);
  Varyings& v = out.varyings;
  const vec3 N = v.n_eye;
  v.color = shade_opengl(*u.material, *u.light_model, u.lights, v.p_eye, N);
  if (u.light_model->two_side) {
    v.color_back = shade_opengl(*u.material, *u.light_model, u.lights, v.p_eye, -N);
  }
  return out;
}

// Facing only: it chooses which of the two colours the fragments read.
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& /*u*/) {
  return facing_only(a, b, c);
}

// Default fragment processing: color <- c_blinn-phong^p (the visible side's), textured.
// The N AOV is the interpolated n_e^p renormalized (flipped with the colour on a back face).
// lecture 06: the fragment only reads the interpolated colour
// lecture 08: the old pipeline's default fragment processing
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u) {
  const bool back = !in.triangle.front_facing && u.light_model->two_side;
  const vec4 c_p = back ? in.varyings.color_back : in.varyings.color;
  const vec3 N = normalize_or_zero(in.varyings.n_eye);
  FragmentOut out;
  out.color = modulate_texture(c_p, *u.material, in.varyings.uv);
  out.n_eye = back ? -N : N;
  return out;
}

// The same fragment shader over a batch (fragment_batch.h): the N AOV, then the visible side's
// blended colour, then the texture.
void fragment_shader(FragmentBatch& f, const Uniforms& u) {
  const bool two_side = u.light_model->two_side;
  if (f.normal_aov) normalize_normals(f, two_side);  // for the N AOV only
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < f.count; ++i) {
      const bool back = two_side && !f.front[i];
      f.out_color[k][i] = back ? f.color_back[k][i] : f.color[k][i];
    }
  }
  modulate_texture(f, *u.material);
}

// Gouraud reads the blended colours (the back one, and the facing, only with two_side), the
// normal only for the N AOV, and the texture coordinates if textured.
VaryingsRead varyings_read(const Uniforms& u, bool normal_aov) {
  VaryingsRead read;
  read.color = true;
  read.n_eye = normal_aov;
  read.color_back = read.facing = u.light_model->two_side;
  read.uv = u.material->texture != nullptr;
  return read;
}

// The same vertex shader over a run of vertices: transform each, then light them all at once
// (lighting_batch.h: the same equation over a batch), front side and, with two_side, back side.
void vertex_shader(std::span<const VertexIn> in, std::span<VertexOut> out, const Uniforms& u) {
  const int n = int(in.size());
  alignas(64) float p[3][kVertexRun], N[3][kVertexRun], c[4][kVertexRun];
  for (int i = 0; i < n; ++i) {
    out[i] = transform_vertex(in[i], u);
    for (int k = 0; k < 3; ++k) {
      p[k][i] = out[i].varyings.p_eye[k];
      N[k][i] = out[i].varyings.n_eye[k];
    }
  }
  const auto light = [&](vec4 Varyings::*color) {
    shade_opengl(*u.material, *u.light_model, u.lights, n, {p[0], p[1], p[2]}, {N[0], N[1], N[2]},
                 {c[0], c[1], c[2], c[3]});
    for (int i = 0; i < n; ++i) out[i].varyings.*color = vec4(c[0][i], c[1][i], c[2][i], c[3][i]);
  };
  light(&Varyings::color);
  if (u.light_model->two_side) {
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < n; ++i) N[k][i] = -N[k][i];
    light(&Varyings::color_back);
  }
}

}  // namespace rayster::gouraud
