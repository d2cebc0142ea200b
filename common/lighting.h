// lighting.h: the OpenGL lighting model, exactly as docs/conventions.md writes it (seed: "Shading
// in OpenGL"):
//
//   color = e_m + a_m * A_global
//         + sum_i att_i * spot_i * ( a_m * a_i
//                                  + max(n.VP, 0) * d_m * d_i
//                                  + f_i * max(n.h, 0)^s_m * s_m * s_i )
//
// evaluated in eye space, each channel clamped to [0, 1] afterwards, alpha = d_m's alpha.
// lighting.cpp is the reference, one point at a time (--explain, the decomposition maps, the
// reference path); lighting_batch.h lights a batch of points for the renders.
#pragma once

#include <span>
#include <vector>

#include "common/light.h"
#include "common/material.h"
#include "common/math.h"

namespace rayster {

// A light moved into eye space once per frame.
struct EyeLight {
  vec4 position;        // eye space; w = 0: unit direction towards the light
  vec3 spot_direction;  // eye space, unit
  float cos_cutoff;     // cos(spot_cutoff); only used when `spot`
  float spot_exponent;
  bool spot;                        // positional light with a cutoff other than 180
  vec3 ambient, diffuse, specular;  // a_i, d_i, s_i (rgb)
  float k0, k1, k2;                 // constant, linear, quadratic attenuation
};

// World-frame lights go through the view matrix; eye-frame lights are taken as they are.
std::vector<EyeLight> lights_to_eye(std::span<const Light> lights, const mat4& view);

// One light's contribution, every factor kept apart (already multiplied by att * spot).
// lecture 10: one light's terms kept apart (ambient, diffuse, specular, att, spot)
struct LightTerms {
  vec3 ambient{0.0f};        // att * spot * a_m * a_i
  vec3 diffuse{0.0f};        // att * spot * max(n.VP, 0) * d_m * d_i
  vec3 specular{0.0f};       // att * spot * f * max(n.h, 0)^s_m * s_m * s_i
  float attenuation = 1.0f;  // att_i
  float spot = 1.0f;         // spot_i
  float n_dot_vp = 0.0f;     // n.VP (unclamped)
  float n_dot_h = 0.0f;      // n.h (unclamped)
  vec3 vp{0.0f};             // unit vector towards the light
  vec3 h{0.0f};              // half vector
};

struct LightingTerms {
  vec3 emission{0.0f};        // e_m
  vec3 global_ambient{0.0f};  // a_m * A_global
  std::vector<LightTerms> lights;
  vec3 sum{0.0f};    // everything added up, before the clamp
  vec4 color{0.0f};  // clamped to [0, 1]; alpha = d_m.a
};

// The clamped colour at one point (the scalar shaders; renders use lighting_batch.h).
vec4 shade_opengl(const Material& m, const LightModel& model, std::span<const EyeLight> lights,
                  vec3 p_eye, vec3 n_eye);
// The same equation with each term kept (for --explain and the decomposition maps).
LightingTerms lighting_terms(const Material& m, const LightModel& model,
                             std::span<const EyeLight> lights, vec3 p_eye, vec3 n_eye);

}  // namespace rayster
