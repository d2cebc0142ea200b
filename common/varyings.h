// varyings.h: what the vertex shader attaches to each vertex "as varying" (seed: "Old
// pipeline" / "Programmable pipeline"), and how both renderers blend it across a triangle.
//
// A plain fixed-size struct: 16 floats, no allocation. The ray caster blends it with the hit's
// barycentrics; the rasterizer with its perspective-corrected (or, with --interp affine,
// screen-space) barycentrics. Both call the same interpolate().
#pragma once

#include "common/math.h"

namespace rayster {

// lecture 08: the varyings, what the vertex shader attaches to each vertex
// lecture 09: uv is one more varying
struct Varyings {
  vec3 p_eye{0.0f};       // v_e: the vertex in eye space
  vec3 n_eye{0.0f};       // n_e: the normal in eye space (unit at vertices, not in between)
  vec2 uv{0.0f};          // texture coordinates (s, t)
  vec4 color{0.0f};       // c_blinn-phong: the lit colour (Gouraud), front side
  vec4 color_back{0.0f};  // the lit colour of the back side (Gouraud with two_side)
};
static_assert(sizeof(Varyings) == 16 * sizeof(float), "Varyings is 16 floats, no padding");

// w0 * a + w1 * b + w2 * c for one varying (w0 + w1 + w2 = 1).
template <class T>
inline T blend(const T& a, const T& b, const T& c, float w0, float w1, float w2) {
  return w0 * a + w1 * b + w2 * c;
}

// Every varying blended, field by field.
// lecture 06: colours smeared across the triangle, w0 * a + w1 * b + w2 * c
inline Varyings interpolate(const Varyings& a, const Varyings& b, const Varyings& c, float w0,
                            float w1, float w2) {
  Varyings v;
  v.p_eye = blend(a.p_eye, b.p_eye, c.p_eye, w0, w1, w2);
  v.n_eye = blend(a.n_eye, b.n_eye, c.n_eye, w0, w1, w2);
  v.uv = blend(a.uv, b.uv, c.uv, w0, w1, w2);
  v.color = blend(a.color, b.color, c.color, w0, w1, w2);
  v.color_back = blend(a.color_back, b.color_back, c.color_back, w0, w1, w2);
  return v;
}

}  // namespace rayster
