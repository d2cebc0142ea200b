// material.h: glMaterialfv's fields (seed: "Materials in OpenGL"), with OpenGL's defaults.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/math.h"
#include "common/texture.h"

namespace rayster {

struct Material {
  std::string name;
  vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};   // k_e, GL_EMISSION
  vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};    // k_a, GL_AMBIENT
  vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};    // k_d, GL_DIFFUSE (its alpha is the fragment's alpha)
  vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};   // k_s, GL_SPECULAR
  float shininess = 0.0f;                  // n_s, GL_SHININESS, in [0, 128]
  std::shared_ptr<const Texture> texture;  // modulates the lit colour (GL_MODULATE); may be null
  TextureFilter texture_filter = TextureFilter::Bilinear;
  std::string source;              // "" when the scene file defines it; else the .mtl it came from
  std::vector<std::string> notes;  // from a .mtl: what was used, ignored, warned about (info)
};

std::string to_string(const Material& m);

}  // namespace rayster
