// flat.cpp: flat shading (seed: "rendering with per triangle normals leads to faceted
// appearance"): the triangle, not the vertex or the fragment, is what gets lit, once.
#include "common/flat.h"

#include "common/fragment_batch.h"

namespace rayster::flat {

// v_e, n_e and (s, t) go on as varyings; only uv is read later (for the texture).
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u) {
  return transform_vertex(in, u);
}

// One normal per triangle: N <- normalize((v_e1 - v_e0) x (v_e2 - v_e0)), which points towards
// the eye exactly when the triangle is front-facing (counter-clockwise). One colour: shade with
// L, V, N at the centroid. A back face is lit with -N under two_side, else with N as it is
// (OpenGL's default, two_side false: N then points away from the eye).
// lecture 06: flat shading for contrast, one face normal lit once per triangle
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& u) {
  const vec3 v_e0 = a.p_eye, v_e1 = b.p_eye, v_e2 = c.p_eye;
  TriangleOut out;
  out.front_facing = is_front_facing(v_e0, v_e1, v_e2);
  vec3 N = normalize_or_zero(glm::cross(v_e1 - v_e0, v_e2 - v_e0));
  if (!out.front_facing && u.light_model->two_side) N = -N;
  const vec3 centroid = (v_e0 + v_e1 + v_e2) / 3.0f;
  out.flat_color = shade_opengl(*u.material, *u.light_model, u.lights, centroid, N);
  out.face_normal = N;
  return out;
}

// color <- the triangle's colour, times the texture at the interpolated (s, t).
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u) {
  FragmentOut out;
  out.color = modulate_texture(in.triangle.flat_color, *u.material, in.varyings.uv);
  out.n_eye = in.triangle.face_normal;
  return out;
}

// The same fragment shader over a batch (fragment_batch.h): each fragment takes its
// triangle's colour and face normal, then the texture.
void fragment_shader(FragmentBatch& f, const Uniforms& u) {
  for (int i = 0; i < f.count; ++i) {
    const TriangleOut& t = f.object->triangles[std::size_t(f.prim[i])];
    for (int k = 0; k < 4; ++k) f.out_color[k][i] = t.flat_color[k];
    if (f.normal_aov)
      for (int k = 0; k < 3; ++k) f.out_n[k][i] = t.face_normal[k];
  }
  modulate_texture(f, *u.material);
}

// Flat reads only the texture coordinates (if textured): colour and normal are per triangle.
VaryingsRead varyings_read(const Uniforms& u, bool /*normal_aov*/) {
  VaryingsRead read;
  read.uv = u.material->texture != nullptr;
  return read;
}

}  // namespace rayster::flat
