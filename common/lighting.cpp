// lighting.cpp: the OpenGL lighting model (seed: "Shading in OpenGL"; DESIGN.md, "Shading"):
//
//   I = k_e + k_a I_La
//     + sum_j 1/(a_j + b_j r_j + c_j r_j^2) * spot_j
//             * [ k_a I_La,j + B_j { k_d I_Ld,j (N.L_j) + k_s I_Ls,j (N.H_j)_+^n_s } ]
//
// In DESIGN.md's names: k_e = e_m, k_a = a_m, k_d = d_m, k_s = s_m (the specular colour),
// n_s = the exponent (DESIGN.md's other s_m, GL_SHININESS), I_La = A_global, I_La,j = a_i,
// I_Ld,j = d_i, I_Ls,j = s_i, L_j = VP, H_j = h, B_j = f_i, spot_j = spot_i.
//
// The equation is written once, in light_fragment(); shade_opengl() (renders) and
// lighting_terms() (--explain, decomposition maps) differ only in what they do with the terms.
#include "common/lighting.h"

#include <algorithm>
#include <cmath>

namespace rayster {

namespace {

// x^e with 0^0 = 1, stated rather than left to std::pow. DESIGN.md: "max(n.h, 0)^s_m with
// s_m = 0 is 1": with shininess 0 the highlight is f_i * s_m * s_i over the whole lit side, and
// a spot exponent of 0 gives a uniform cone. (std::pow(0, 0) happens to return 1 as well, but
// the lighting model is the contract here, not the maths library.)
inline float pow_0_0_is_1(float x, float e) {
  return e == 0.0f ? 1.0f : std::pow(x, e);
}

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
// `sink` sees the scene-wide terms once and each light's terms as they are computed.
template <class Sink>
inline vec3 light_fragment(const Material& m, const LightModel& model,
                           std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye,
                           const Sink& sink) {
  const vec3 k_e = vec3(m.emission);
  const vec3 k_a = vec3(m.ambient);
  const vec3 k_d = vec3(m.diffuse);
  const vec3 k_s = vec3(m.specular);
  const float n_s = m.shininess;

  // k_e + k_a I_La: emission and the global ambient light.
  const vec3 emission = k_e;
  const vec3 global_ambient = k_a * vec3(model.ambient);
  sink.scene(emission, global_ambient);
  vec3 sum = emission + global_ambient;

  // V: towards the viewer. A local viewer looks from the eye (the seed's V <- normalize(-v_e));
  // otherwise the viewer is at infinity on +z, OpenGL's default.
  const vec3 V = model.local_viewer ? glm::normalize(-p_eye) : vec3(0.0f, 0.0f, 1.0f);
  const vec3& N = n_eye;  // unit: the shader programs normalize it

  for (const EyeLight& light : lights) {
    // L_j = VP: unit vector from P towards the light; r_j its distance (positional lights).
    // Directional: position.xyz is already the unit direction (lights_to_eye), and the seed says
    // "the attenuation and spotlight terms are ignored": att = spot = 1.
    vec3 VP;
    float att = 1.0f;
    float spot = 1.0f;
    if (light.position.w == 0.0f) {
      VP = vec3(light.position);
    } else {
      // GL_POSITION is homogeneous: the light sits at xyz / w.
      const vec3 to_light = vec3(light.position) / light.position.w - p_eye;
      const float r = glm::length(to_light);
      VP = to_light / r;
      // 1 / (a_j + b_j r_j + c_j r_j^2)
      att = 1.0f / (light.k0 + light.k1 * r + light.k2 * r * r);
      if (light.spot) {
        // c = (-VP) . S_j; inside the cone (c >= cos beta_j) the spot term is c^e_j, else 0.
        // max(c, 0): cos(radians(90)) in float is -4e-8, and pow of a negative is NaN.
        const float c = glm::dot(-VP, light.spot_direction);
        spot = c >= light.cos_cutoff ? pow_0_0_is_1(std::max(c, 0.0f), light.spot_exponent) : 0.0f;
      }
    }

    // H_j = normalize(L_j + V). L_j = -V (light exactly behind the viewer's line) has no half
    // vector; take h = 0 there, so the highlight is 0 (or 1 with shininess 0, as for n.h = 0).
    const vec3 half = VP + V;
    const float half_len = glm::length(half);
    const vec3 h = half_len > 0.0f ? half / half_len : vec3(0.0f);

    const float n_dot_vp = glm::dot(N, VP);
    const float n_dot_h = glm::dot(N, h);
    // B_j (DESIGN.md's f_i): 1 on the side of the surface facing the light, else no highlight.
    const float B = n_dot_vp > 0.0f ? 1.0f : 0.0f;

    const float scale = att * spot;
    LightTerms t;
    t.ambient = scale * k_a * light.ambient;                             // k_a I_La,j
    t.diffuse = scale * std::max(n_dot_vp, 0.0f) * k_d * light.diffuse;  // k_d I_Ld,j (N.L)_+
    t.specular = scale * B * pow_0_0_is_1(std::max(n_dot_h, 0.0f), n_s) * k_s *
                 light.specular;  // B_j k_s I_Ls,j (N.H)_+^n_s
    t.attenuation = att;
    t.spot = spot;
    t.n_dot_vp = n_dot_vp;
    t.n_dot_h = n_dot_h;
    t.vp = VP;
    t.h = h;
    sink.light(t);
    sum += t.ambient + t.diffuse + t.specular;
  }
  return sum;
}

// Each channel clamped to [0, 1] (as a fixed-function framebuffer stores it); alpha is k_d's.
inline vec4 clamp_color(vec3 sum, const Material& m) {
  return glm::clamp(vec4(sum, m.diffuse.w), 0.0f, 1.0f);
}

}  // namespace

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

vec4 shade_opengl(const Material& m, const LightModel& model, std::span<const EyeLight> lights,
                  vec3 p_eye, vec3 n_eye) {
  return clamp_color(light_fragment(m, model, lights, p_eye, n_eye, DiscardTerms{}), m);
}

LightingTerms lighting_terms(const Material& m, const LightModel& model,
                             std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye) {
  LightingTerms terms;
  terms.lights.reserve(lights.size());
  terms.sum = light_fragment(m, model, lights, p_eye, n_eye, KeepTerms{&terms});
  terms.color = clamp_color(terms.sum, m);
  return terms;
}

}  // namespace rayster
