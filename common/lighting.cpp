// lighting.cpp: the OpenGL lighting model (seed: "Shading in OpenGL"; docs/conventions.md,
// "Shading"):
//
//   I = k_e + k_a I_La
//     + sum_j 1/(a_j + b_j r_j + c_j r_j^2) * spot_j
//             * [ k_a I_La,j + B_j { k_d I_Ld,j (N.L_j) + k_s I_Ls,j (N.H_j)_+^n_s } ]
//
// In docs/conventions.md's names: k_e = e_m, k_a = a_m, k_d = d_m, k_s = s_m (the specular colour),
// n_s = the exponent (docs/conventions.md's other s_m, GL_SHININESS), I_La = A_global, I_La,j =
// a_i, I_Ld,j = d_i, I_Ls,j = s_i, L_j = VP, H_j = h, B_j = f_i, spot_j = spot_i.
//
// One light's share is written once, in lighting_equation.h; light_fragment() adds them up for
// one point. shade_opengl() and lighting_terms() (--explain, decomposition maps) differ only in
// what they do with the terms; renders shade batches of points (lighting_batch.cpp).
#include "common/lighting.h"

#include <cmath>

#include "common/lighting_equation.h"

namespace rayster {

namespace {

// A sink that keeps nothing: the render path. Everything it would receive is dead code once
// light_fragment() is inlined, so shade_opengl() allocates nothing and stores nothing extra.
struct DiscardTerms {
  void scene(vec3 /*emission*/, vec3 /*global_ambient*/) const {}
  void light(const LightTerms& /*terms*/) const {}
};

// A sink that keeps every term: the explain path.
struct KeepTerms {
  LightingTerms* out;
  void scene(vec3 emission, vec3 global_ambient) const {
    out->emission = emission;
    out->global_ambient = global_ambient;
  }
  void light(const LightTerms& terms) const { out->lights.push_back(terms); }
};

// The lighting equation at eye-space point P with unit normal n; returns the unclamped sum.
// `sink` sees the scene-wide terms once and each light's terms as they are computed
// (lighting_equation.h has one light's share; lighting_batch.cpp runs the same lines over a
// batch of fragments).
template <class Sink>
// lecture 07: the highlight term B_j k_s I_Ls,j (N.H)^n_s
// lecture 10: the OpenGL lighting equation, term by term
inline vec3 light_fragment(const Material& m, const LightModel& model,
                           std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye,
                           const Sink& sink) {
  // k_e + k_a I_La: emission and the global ambient light.
  sink.scene(vec3(m.emission), vec3(m.ambient) * vec3(model.ambient));
  vec3 sum = lighting::scene_terms(m, model);

  const lighting::MaterialTerms k = lighting::material_terms(m);
  const vec3 V = lighting::viewer_direction(model.local_viewer, p_eye);
  const vec3& N = n_eye;  // unit: the shader programs normalize it
  for (const EyeLight& light : lights) {
    const LightTerms t = lighting::light_terms(k, light, lighting::kind_of(light), p_eye, N, V);
    sink.light(t);
    sum += t.ambient + t.diffuse + t.specular;
  }
  return sum;
}

}  // namespace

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
  return lighting::clamp_color(light_fragment(m, model, lights, p_eye, n_eye, DiscardTerms{}),
                               m.diffuse.w);
}

LightingTerms lighting_terms(const Material& m, const LightModel& model,
                             std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye) {
  LightingTerms terms;
  terms.lights.reserve(lights.size());
  terms.sum = light_fragment(m, model, lights, p_eye, n_eye, KeepTerms{&terms});
  terms.color = lighting::clamp_color(terms.sum, m.diffuse.w);
  return terms;
}

}  // namespace rayster
