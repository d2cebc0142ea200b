// lighting.cpp: the OpenGL lighting model at one point, as lecture 10 writes it (seed: "Shading
// in OpenGL"; docs/conventions.md, "Shading"):
//
//   I = k_e + k_a I_La
//     + sum_j 1/(a_j + b_j r_j + c_j r_j^2) * spot_j
//             * [ k_a I_La,j + B_j { k_d I_Ld,j (N.L_j) + k_s I_Ls,j (N.H_j)_+^n_s } ]
//
// In docs/conventions.md's names: k_e = e_m, k_a = a_m, k_d = d_m, k_s = s_m (the specular colour),
// n_s = the exponent (docs/conventions.md's other s_m, GL_SHININESS), I_La = A_global, I_La,j =
// a_i, I_Ld,j = d_i, I_Ls,j = s_i, L_j = VP, H_j = h, B_j = f_i, spot_j = spot_i.
//
// This is the reference: one point, std::pow, a branch for each kind of light. --explain, the
// decomposition maps and the reference path call it. Renders light whole batches of points with
// the same equation rearranged for SIMD (lighting_batch.cpp, lighting_equation.h);
// tests/test_lighting.cpp measures how far the two may differ.
#include "common/lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rayster {

namespace {

// x^e with 0^0 = 1 (docs/conventions.md: shininess 0 lights the whole lit side; a spot
// exponent of 0 gives a uniform cone). std::pow gives 1 for pow(0, 0) too; the test says so.
float pow_0_0_is_1(float x, float e) {
  return e == 0.0f ? 1.0f : std::pow(x, e);
}

constexpr float kMaxFloat = std::numeric_limits<float>::max();

// V: towards the viewer, from P. A local viewer sits at the eye (the seed's V <- normalize(-v_e));
// at the eye itself (a Gouraud vertex there) there is no direction, and the view axis +z is
// taken. Otherwise the viewer is at infinity on +z, OpenGL's default.
vec3 viewer_direction(bool local_viewer, vec3 p_eye) {
  if (!local_viewer) return vec3(0.0f, 0.0f, 1.0f);
  return glm::length(p_eye) > 0.0f ? glm::normalize(-p_eye) : vec3(0.0f, 0.0f, 1.0f);
}

// lecture 10: one light's share, every factor kept apart
LightTerms one_light(const Material& m, const EyeLight& light, vec3 P, vec3 N, vec3 V) {
  LightTerms t;
  if (light.position.w == 0.0f) {
    // A directional light: position.xyz is the unit direction towards it (lights_to_eye); the
    // seed: "the attenuation and spotlight terms are ignored".
    t.vp = vec3(light.position);
  } else {
    // A positional light sits at xyz / w (GL_POSITION is homogeneous), r_j away from P.
    const vec3 to_light = vec3(light.position) / light.position.w - P;
    const float r = glm::length(to_light);
    // A light exactly at P has no direction from P: VP = 0, so it gives its ambient term only.
    t.vp = r > 0.0f ? to_light / r : vec3(0.0f);
    // At the light itself with no constant term the attenuation is 1/0: take the largest
    // float instead of infinity, so that a zero factor beside it gives 0, never NaN.
    t.attenuation = std::min(1.0f / (light.k0 + light.k1 * r + light.k2 * r * r), kMaxFloat);
    if (light.spot) {
      // c: the cosine of the angle off the spot's axis; outside the cone no light at all.
      const float c = glm::dot(-t.vp, light.spot_direction);
      t.spot = c >= light.cos_cutoff ? pow_0_0_is_1(std::max(c, 0.0f), light.spot_exponent) : 0.0f;
    }
  }
  // H_j = normalize(L_j + V); with L_j = -V there is no half vector: h = 0, no highlight.
  const vec3 half = t.vp + V;
  t.h = glm::length(half) > 0.0f ? glm::normalize(half) : vec3(0.0f);
  t.n_dot_vp = glm::dot(N, t.vp);
  t.n_dot_h = glm::dot(N, t.h);

  const float scale = t.attenuation * t.spot;
  t.ambient = scale * vec3(m.ambient) * light.ambient;  // k_a I_La,j
  t.diffuse =
      scale * std::max(t.n_dot_vp, 0.0f) * vec3(m.diffuse) * light.diffuse;  // k_d I_Ld,j (N.L)
  // B_j: a highlight only on the side of the surface that faces the light.
  if (t.n_dot_vp > 0.0f)
    t.specular = scale * pow_0_0_is_1(std::max(t.n_dot_h, 0.0f), m.shininess) * vec3(m.specular) *
                 light.specular;  // k_s I_Ls,j (N.H)_+^n_s
  return t;
}

}  // namespace

// lecture 07: the highlight term B_j k_s I_Ls,j (N.H)^n_s
// lecture 10: the OpenGL lighting equation, term by term
LightingTerms lighting_terms(const Material& m, const LightModel& model,
                             std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye) {
  LightingTerms terms;
  // k_e + k_a I_La: emission and the global ambient light.
  terms.emission = vec3(m.emission);
  terms.global_ambient = vec3(m.ambient) * vec3(model.ambient);
  terms.sum = terms.emission + terms.global_ambient;
  // V: towards the viewer: from the eye (local viewer, the seed's V <- normalize(-v_e)) or, as
  // OpenGL's default, from infinitely far on +z.
  const vec3 V = viewer_direction(model.local_viewer, p_eye);
  const vec3& N = n_eye;  // unit: the shader programs normalize it
  for (const EyeLight& light : lights) {
    const LightTerms t = one_light(m, light, p_eye, N, V);
    terms.lights.push_back(t);
    terms.sum += t.ambient + t.diffuse + t.specular;
  }
  // Each channel clamped to [0, 1], as a fixed-function framebuffer stores it; alpha is d_m's.
  terms.color = glm::clamp(vec4(terms.sum, m.diffuse.w), 0.0f, 1.0f);
  return terms;
}

// lecture 10: light frames, world lights through the view matrix, eye lights as they are
std::vector<EyeLight> lights_to_eye(std::span<const Light> lights, const mat4& view) {
  std::vector<EyeLight> out;
  out.reserve(lights.size());
  // "as if glLight were called right after the viewing transform": positions go through the
  // view matrix, directions through its rotation (the upper 3x3) only.
  const mat3 view_rotation = mat3(view);
  for (const Light& l : lights) {
    const bool world = l.frame == LightFrame::World;
    EyeLight e;
    if (l.directional()) {
      const vec3 towards = world ? view_rotation * vec3(l.position) : vec3(l.position);
      e.position = vec4(glm::normalize(towards), 0.0f);
    } else {
      e.position = world ? view * l.position : l.position;  // w kept (homogeneous)
    }
    e.spot_direction = glm::normalize(world ? view_rotation * l.spot_direction : l.spot_direction);
    e.cos_cutoff = std::cos(glm::radians(l.spot_cutoff));
    e.spot_exponent = l.spot_exponent;
    e.spot = !l.directional() && l.spot();  // the seed: directional lights ignore the spot
    e.ambient = vec3(l.ambient);
    e.diffuse = vec3(l.diffuse);
    e.specular = vec3(l.specular);
    e.k0 = l.constant_attenuation;
    e.k1 = l.linear_attenuation;
    e.k2 = l.quadratic_attenuation;
    out.push_back(e);
  }
  return out;
}

// lecture 06: what the Gouraud vertex shader calls at each vertex
// lecture 08: the one lighting function both shader programs call
vec4 shade_opengl(const Material& m, const LightModel& model, std::span<const EyeLight> lights,
                  vec3 p_eye, vec3 n_eye) {
  // lighting_terms' sum, without keeping the terms.
  vec3 sum = vec3(m.emission) + vec3(m.ambient) * vec3(model.ambient);
  const vec3 V = viewer_direction(model.local_viewer, p_eye);
  for (const EyeLight& light : lights) {
    const LightTerms t = one_light(m, light, p_eye, n_eye, V);
    sum += t.ambient + t.diffuse + t.specular;
  }
  return glm::clamp(vec4(sum, m.diffuse.w), 0.0f, 1.0f);
}

}  // namespace rayster
