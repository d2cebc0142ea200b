#include "common/render_options.h"

namespace rayster {

std::string to_string(ShadingMode m) {
  switch (m) {
    case ShadingMode::Flat:
      return "flat";
    case ShadingMode::Gouraud:
      return "gouraud";
    case ShadingMode::Phong:
      return "phong";
  }
  return "?";
}

std::string to_string(Interpolation i) {
  return i == Interpolation::Perspective ? "perspective" : "affine";
}

std::string to_string(CullMode c) {
  return c == CullMode::None ? "none" : "back";
}

std::string to_string(RenderPath p) {
  return p == RenderPath::Fast ? "fast" : "reference";
}

}  // namespace rayster
