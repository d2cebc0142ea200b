#include "common/math.h"

#include <fmt/core.h>

namespace rayster {

// fmt's plain {} prints the shortest text that reads back as the same float (0.05, not
// 0.0500000007).
std::string to_string(vec2 v) {
  return fmt::format("({}, {})", v.x, v.y);
}
std::string to_string(vec3 v) {
  return fmt::format("({}, {}, {})", v.x, v.y, v.z);
}
std::string to_string(vec4 v) {
  return fmt::format("({}, {}, {}, {})", v.x, v.y, v.z, v.w);
}

std::string to_string(const mat4& m, const std::string& indent) {
  std::string s;
  for (int row = 0; row < 4; ++row) {
    // GLM indexes m[column][row].
    s += fmt::format("{}[{:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} ]\n", indent, m[0][row], m[1][row],
                     m[2][row], m[3][row]);
  }
  return s;
}

}  // namespace rayster
