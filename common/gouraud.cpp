// gouraud.cpp: Gouraud interpolation, the seed's "Old pipeline" slide (see gouraud.h): the
// vertex shader lights, the rasterizer or the ray hit blends colours, the fragment shader only
// reads the blend.
#include "common/gouraud.h"

namespace rayster::gouraud {

// Default vertex processing:
//   N <- normalize(n_e)                     (transform_vertex already did: GL_NORMALIZE)
//   L, V <- lighting and viewing directions  (inside shade_opengl, at v_e)
//   c_blinn-phong <- shade with L, V, N, k_d, k_s, n_s; attach it to the vertex as "varying"
//   v_j <- project v to image               (gl_Position, from transform_vertex)
// With two_side the back side gets its own colour, lit with -N (OpenGL lights both sides of
// every vertex and picks one per triangle).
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
TriangleOut triangle_stage(const VertexOut& a, const VertexOut& b, const VertexOut& c,
                           const Uniforms& /*u*/) {
  return facing_only(a, b, c);
}

// Default fragment processing: color <- c_blinn-phong^p (the visible side's), textured.
// The N AOV is the interpolated n_e^p renormalized (flipped with the colour on a back face).
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u) {
  const bool back = !in.triangle.front_facing && u.light_model->two_side;
  const vec4 c_p = back ? in.varyings.color_back : in.varyings.color;
  const vec3 N = normalize_or_zero(in.varyings.n_eye);
  FragmentOut out;
  out.color = modulate_texture(c_p, *u.material, in.varyings.uv);
  out.n_eye = back ? -N : N;
  return out;
}

}  // namespace rayster::gouraud
