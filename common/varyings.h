// varyings.h: what the vertex shader attaches to each vertex "as varying" (seed: "Old
// pipeline" / "Programmable pipeline"), and how both renderers blend it across a triangle.
//
// A plain fixed-size struct: 16 floats, no allocation. The ray caster blends it with the hit's
// barycentrics; the rasterizer with its perspective-corrected (or, with --interp affine,
// screen-space) barycentrics. Both call the same interpolate().
#pragma once

#include "common/math.h"

namespace rayster {

struct Varyings {
  vec3 p_eye{0.0f};       // v_e: the vertex in eye space
  vec3 n_eye{0.0f};       // n_e: the normal in eye space (unit at vertices, not in between)
  vec2 uv{0.0f};          // texture coordinates (s, t)
  vec4 color{0.0f};       // c_blinn-phong: the lit colour (Gouraud), front side
  vec4 color_back{0.0f};  // the lit colour of the back side (Gouraud with two_side)
};
static_assert(sizeof(Varyings) == 16 * sizeof(float), "Varyings is 16 floats, no padding");

// w0 * a + w1 * b + w2 * c, field by field (w0 + w1 + w2 = 1).
inline Varyings interpolate(const Varyings& a, const Varyings& b, const Varyings& c, float w0,
                            float w1, float w2) {
  Varyings v;
  v.p_eye = w0 * a.p_eye + w1 * b.p_eye + w2 * c.p_eye;
  v.n_eye = w0 * a.n_eye + w1 * b.n_eye + w2 * c.n_eye;
  v.uv = w0 * a.uv + w1 * b.uv + w2 * c.uv;
  v.color = w0 * a.color + w1 * b.color + w2 * c.color;
  v.color_back = w0 * a.color_back + w1 * b.color_back + w2 * c.color_back;
  return v;
}

}  // namespace rayster
