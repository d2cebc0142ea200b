// phong.cpp: Phong interpolation, the seed's "Programmable pipeline: Phong-interpolated
// normals!" slide (see phong.h): the vertex shader only transforms, the fragment shader lights.
#include "common/phong.h"

#include "common/fragment_batch.h"
#include "common/lighting_batch.h"

namespace rayster::phong {

// Vertex shader:
//   attach n_e to vertex as "varying"; attach v_e to vertex as "varying"
//   v_i <- project v to image
// lecture 08: the Phong vertex shader (attach n_e and v_e as varyings)
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u) {
  return transform_vertex(in, u);
}

// Facing only: a two_side back face flips N in the fragment shader.
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& /*u*/) {
  return facing_only(a, b, c);
}

// Fragment shader:
//   N <- normalize(n_e^p)         (blended unit normals are shorter than 1: renormalize)
//   L <- lighting direction, using v_e^p
//   V <- normalize(-v_e^p)        (with local_viewer; OpenGL's default viewer is at infinity,
//                                  V = (0, 0, 1): the light model decides, as in Gouraud)
//   color <- shade with L, V, N, k_d, k_s, n_s; then GL_MODULATE by the texture
// lecture 07: lit at every pixel: the highlight is found wherever it falls
// lecture 08: the Phong fragment shader
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u) {
  vec3 N = normalize_or_zero(in.varyings.n_eye);
  if (!in.triangle.front_facing && u.light_model->two_side) N = -N;
  const vec3 v_e = in.varyings.p_eye;
  FragmentOut out;
  out.color = modulate_texture(shade_opengl(*u.material, *u.light_model, u.lights, v_e, N),
                               *u.material, in.varyings.uv);
  out.n_eye = N;
  return out;
}

// The same fragment shader over a batch (fragment_batch.h), step by step as above:
//   N <- normalize(n_e^p), flipped on two_side back faces      (normalize_normals)
//   color <- shade with L, V, N at v_e^p, all points at once    (lighting_batch.h)
//   GL_MODULATE by the texture                                  (modulate_texture)
void fragment_shader(FragmentBatch& f, const Uniforms& u) {
  normalize_normals(f, u.light_model->two_side);
  shade_opengl(*u.material, *u.light_model, u.lights, f.count, {f.p_eye[0], f.p_eye[1], f.p_eye[2]},
               {f.out_n[0], f.out_n[1], f.out_n[2]},
               {f.out_color[0], f.out_color[1], f.out_color[2], f.out_color[3]});
  modulate_texture(f, *u.material);
}

// Phong reads the eye-space point and normal (the facing with two_side, the texture coordinates
// if textured); the normal is lit with, so it is read whether or not the N AOV is written.
VaryingsRead varyings_read(const Uniforms& u, bool /*normal_aov*/) {
  VaryingsRead read;
  read.p_eye = read.n_eye = true;
  read.facing = u.light_model->two_side;  // a back face flips N
  read.uv = u.material->texture != nullptr;
  return read;
}

}  // namespace rayster::phong
