// shading_explain.h: the fragment half of `--explain X,Y`, shared by both explainers: how the
// pixel's colour came out of the varyings, the shader program and the lighting equation.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/frame.h"
#include "common/hit.h"
#include "common/lighting.h"
#include "common/shader_program.h"

namespace rayster {

struct ShadingExplanation {
  ShadingMode mode;
  Hit hit;
  std::array<float, 3> weights;                   // barycentric weights of vertices 0, 1, 2
  std::array<uvec3::value_type, 3> vertex_index;  // mesh vertex indices
  std::array<Varyings, 3> vertices;  // the varyings the vertex shader wrote at each vertex
  FragmentIn in;                     // interpolated varyings and the triangle's values
  FragmentOut out;                   // the fragment shader's colour and normal
  // Where the lighting equation ran for this pixel: Phong at the fragment (v_e^p, N),
  // flat at the triangle's centroid, Gouraud at each vertex (vertex_terms).
  std::optional<LightingTerms> terms;
  std::optional<std::array<LightingTerms, 3>> vertex_terms;
  vec3 lit_point_eye{0.0f};  // where `terms` was evaluated (flat, phong)
  vec3 lit_normal_eye{0.0f};
  std::optional<vec4> texel;          // the texture's colour at uv, when the material has a texture
  std::array<std::uint8_t, 4> rgba8;  // what the PNG stores
};

// Explains a non-background hit.
ShadingExplanation explain_shading(const Frame& frame, const Hit& hit);
// Text for a student: one term a line, light by light.
std::string to_string(const ShadingExplanation& e, const Frame& frame);
nlohmann::json to_json(const ShadingExplanation& e, const Frame& frame);

nlohmann::json to_json(vec2 v);
nlohmann::json to_json(vec3 v);
nlohmann::json to_json(vec4 v);

}  // namespace rayster
