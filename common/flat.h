// flat.h: flat shading (seed: "rendering with per triangle normals leads to faceted
// appearance"): one colour per triangle, lit once at its centroid with its face normal.
#pragma once

#include "common/shader_program.h"

namespace rayster::flat {

// Passes v_e, n_e and the texture coordinates on (the colour is the triangle's).
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u);
// Face normal from the eye-space vertices, lit at the centroid, for the side facing the eye.
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& u);
// color <- the triangle's colour, modulated by the texture.
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u);
// The same fragment shader over a batch of fragments (the render path), and what it reads
// (normal_aov: the shading normal is written to the N AOV).
void fragment_shader(FragmentBatch& batch, const Uniforms& u);
VaryingsRead varyings_read(const Uniforms& u, bool normal_aov);

}  // namespace rayster::flat
