// gouraud.h: Gouraud interpolation, the "Old pipeline" slide:
//
//   Default vertex processing:             Default fragment processing:
//     L <- determine lighting direction      color <- c_blinn-phong^p
//     V <- determine viewing direction
//     N <- normalize(n_e)
//     c_blinn-phong <- shade with L, V, N, k_d, k_s, n_s
//     attach c_blinn-phong to vertex as "varying"
//     v_j <- project v to image
#pragma once

#include "common/shader_program.h"

namespace rayster::gouraud {

// Lights the vertex (and, with two_side, its back side with -N) and attaches the colours.
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u);
// Facing only.
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& u);
// color <- the interpolated colour of the visible side, modulated by the texture.
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u);
// The same vertex shader over a run of at most kVertexRun vertices, lit all at once.
void vertex_shader(std::span<const VertexIn> in, std::span<VertexOut> out, const Uniforms& u);
// The same fragment shader over a batch of fragments (the render path), and what it reads
// (normal_aov: the shading normal is written to the N AOV).
void fragment_shader(FragmentBatch& batch, const Uniforms& u);
VaryingsRead varyings_read(const Uniforms& u, bool normal_aov);

}  // namespace rayster::gouraud
