// light.h: glLightfv's fields and glLightModelfv's (seed: "Shading in OpenGL"), with
// OpenGL's defaults. Positions and spot directions are given in the light's frame: world
// coordinates (as if glLight were called right after the viewing transform) or eye coordinates
// (a light fixed to the camera).
#pragma once

#include <string>

#include "common/math.h"

namespace rayster {

enum class LightFrame { World, Eye };

struct Light {
  std::string name;
  vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};   // I_La,j
  vec4 diffuse{1.0f, 1.0f, 1.0f, 1.0f};   // I_Ld,j
  vec4 specular{1.0f, 1.0f, 1.0f, 1.0f};  // I_Ls,j
  vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // GL_POSITION; w = 0: directional (towards the light)
  float constant_attenuation = 1.0f;      // a_j
  float linear_attenuation = 0.0f;        // b_j
  float quadratic_attenuation = 0.0f;     // c_j
  vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_cutoff = 180.0f;  // degrees: 180 (no spot) or [0, 90]
  float spot_exponent = 0.0f;  // [0, 128]
  LightFrame frame = LightFrame::World;

  bool directional() const { return position.w == 0.0f; }
  bool spot() const { return spot_cutoff != 180.0f; }
};

struct LightModel {
  vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};  // I_La, GL_LIGHT_MODEL_AMBIENT
  bool local_viewer = false;             // false: V = (0, 0, 1); true: V = normalize(-P)
  bool two_side = false;                 // true: back faces are lit with the negated normal
};

std::string to_string(const Light& l);
std::string to_string(const LightModel& m);

}  // namespace rayster
