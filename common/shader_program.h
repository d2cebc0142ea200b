// shader_program.h: the programmable pipeline's interface (seed: "Programmable pipeline"):
// a vertex shader that runs once per vertex and writes gl_Position and varyings, and a
// fragment shader that runs once per covered pixel and reads the interpolated varyings.
//
// The three programs (flat.h, gouraud.h, phong.h) are the same objects in both renderers; only
// the way the varyings reach the fragment shader (ray hit or rasterized triangle) differs.
#pragma once

#include <cmath>
#include <span>

#include "common/lighting.h"
#include "common/material.h"
#include "common/math.h"
#include "common/render_options.h"
#include "common/varyings.h"

namespace rayster {

// What one draw call's state gives the shaders (GLSL's uniforms, or fixed-function state).
// lecture 08: the programmable pipeline's interface (uniforms, vertex in/out, fragment in/out)
struct Uniforms {
  mat4 model_view{1.0f};     // object -> eye
  mat4 projection{1.0f};     // eye -> clip
  mat3 normal_matrix{1.0f};  // inverse transpose of model_view's upper 3x3 (normals)
  const Material* material = nullptr;
  const LightModel* light_model = nullptr;
  std::span<const EyeLight> lights;
};

// A vertex's attributes, object space.
struct VertexIn {
  vec3 position;
  vec3 normal;
  vec2 texcoord;
};

// What the vertex shader writes: gl_Position (clip space) and the varyings.
struct VertexOut {
  vec4 p_clip;
  Varyings varyings;
};

// What the whole triangle knows (one value per triangle): which side faces the eye, and for
// flat shading its one colour and face normal.
struct TriangleOut {
  bool front_facing = true;
  vec4 flat_color{0.0f};   // flat shading: lit once at the centroid, for the visible side
  vec3 face_normal{0.0f};  // eye space, unit, as used for lighting (flipped for two_side backs)
};

// What the fragment shader reads.
struct FragmentIn {
  Varyings varyings;     // interpolated at the pixel
  TriangleOut triangle;  // the triangle it came from
};

// What the fragment shader writes: the colour and the shading normal (the N AOV).
struct FragmentOut {
  vec4 color;
  vec3 n_eye;
};

// The fixed-function transform every vertex shader starts with: v_e, n_e and gl_Position.
VertexOut transform_vertex(const VertexIn& in, const Uniforms& u);
// Facing (docs/conventions.md): front when dot((v1 - v0) x (v2 - v0), P_eye) < 0, P_eye = v0 in eye
// space.
bool is_front_facing(vec3 p0_eye, vec3 p1_eye, vec3 p2_eye);
// The triangle stage of programs that need only the facing (Gouraud, Phong).
TriangleOut facing_only(const Varyings& a, const Varyings& b, const Varyings& c);
// GL_MODULATE: the lit colour times the texture's colour at uv (unchanged without a texture).
vec4 modulate_texture(vec4 color, const Material& m, vec2 uv);
// normalize(n), or 0 for a zero vector (a degenerate triangle, a zero mesh normal, opposite
// normals blended to nothing): such a point is lit by emission and ambient only, never NaN.
inline vec3 normalize_or_zero(vec3 n) {
  const float len2 = glm::dot(n, n);
  return len2 > 0.0f ? n * (1.0f / std::sqrt(len2)) : vec3(0.0f);
}

// Dispatch to the program for `mode` (flat.h, gouraud.h, phong.h).
VertexOut run_vertex_shader(ShadingMode mode, const VertexIn& in, const Uniforms& u);
TriangleOut run_triangle_stage(ShadingMode mode, const Varyings& a, const Varyings& b,
                               const Varyings& c, const Uniforms& u);
FragmentOut run_fragment_shader(ShadingMode mode, const FragmentIn& in, const Uniforms& u);

// The render path runs the same fragment shaders over a batch of fragments at once
// (fragment_batch.h): each program has a batch form made of the same steps, written as loops
// over the batch.
struct FragmentBatch;
struct VaryingsRead;
// The vertex shader over a run of vertices, out[i] <- vertex_shader(in[i]): Gouraud lights the
// whole run at once (lighting_batch.h); the others run vertex by vertex.
inline constexpr std::size_t kVertexRun = 256;  // at most this many vertices per call
void run_vertex_shader(ShadingMode mode, std::span<const VertexIn> in, std::span<VertexOut> out,
                       const Uniforms& u);
// Which varyings the program's fragment shader reads (the fragment stage interpolates those);
// normal_aov: whether the shading normal is written to the N AOV (colour-only renders: not).
VaryingsRead varyings_read(ShadingMode mode, const Uniforms& u, bool normal_aov);
void run_fragment_shader(ShadingMode mode, FragmentBatch& batch, const Uniforms& u);
// Batch steps the programs share: out_n <- normalize_or_zero(n_e^p), negated on back faces
// when `flip_backs`; and GL_MODULATE of out_color by the texture at uv.
void normalize_normals(FragmentBatch& batch, bool flip_backs);
void modulate_texture(FragmentBatch& batch, const Material& m);

}  // namespace rayster
