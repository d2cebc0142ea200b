// phong.h: Phong interpolation, the "Programmable pipeline: Phong-interpolated normals!" slide:
//
//   Vertex shader:                          Fragment shader:
//     attach n_e to vertex as "varying"       L <- determine lighting direction (using v_e^p)
//     attach v_e to vertex as "varying"       V <- normalize(-v_e^p)
//     v_i <- project v to image               N <- normalize(n_e^p)
//                                             color <- shade with L, V, N, k_d, k_s, n_s
#pragma once

#include "common/shader_program.h"

namespace rayster::phong {

VertexOut vertex_shader(const VertexIn& in, const Uniforms& u);
TriangleOut triangle_stage(const Varyings& a, const Varyings& b, const Varyings& c,
                           const Uniforms& u);
// N <- normalize(n_e^p) (negated on a back face with two_side), lit at v_e^p, textured.
FragmentOut fragment_shader(const FragmentIn& in, const Uniforms& u);
// The same fragment shader over a batch of fragments (the render path), and what it reads
// (normal_aov: the shading normal is written to the N AOV).
void fragment_shader(FragmentBatch& batch, const Uniforms& u);
VaryingsRead varyings_read(const Uniforms& u, bool normal_aov);

}  // namespace rayster::phong
