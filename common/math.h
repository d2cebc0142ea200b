// math.h: the vector types every Rayster file speaks in (GLM, as OpenGL does).
//
// GLM does not tell a point from a vector or one space from another, so names carry the
// space: p_world, p_eye, p_clip, p_ndc, p_window, n_eye (see docs/conventions.md, "Coordinates").
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

namespace rayster {

using glm::ivec2;
using glm::mat3;
using glm::mat4;
using glm::uvec3;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// "(x, y, z)" with enough digits to reproduce a float.
std::string to_string(vec2 v);
std::string to_string(vec3 v);
std::string to_string(vec4 v);
// A matrix as four rows (GLM stores columns; rows read like the textbook).
std::string to_string(const mat4& m, const std::string& indent = "  ");

}  // namespace rayster
