// scene_numbers.h: the numbers a scene's values lead to are finite and within what the
// renderers' float arithmetic (and Embree's rays) can take. A scene loader calls these once
// the values are read and refuses the scene, naming the field, when one returns a problem.
//
// The limits (docs/scene-format.md, "Limits"): every matrix built from the scene (view,
// projection, model, normal matrix) and every world-space vertex finite; the camera's rays
// within Embree's range (|origin|, |direction| components at most kMaxRayComponent, direction
// non-zero); light positions, once in eye space and divided by w, finite and within the same
// range; colours within +-kMaxColorComponent, so that no product of the lighting equation
// overflows.
#pragma once

#include <optional>
#include <string>

#include "common/camera.h"
#include "common/light.h"
#include "common/math.h"
#include "common/mesh.h"

namespace rayster {

// Embree 3 refuses rays with a component beyond 1.844e18 (its FLT_LARGE).
inline constexpr float kMaxRayComponent = 1e18f;
inline constexpr float kMaxColorComponent = 1e6f;

// The camera at this image size: its matrices, its basis and the rays of the corner and
// centre pixels.
std::optional<std::string> camera_problem(const CameraSettings& camera, int width, int height);

// An object's model matrix, its normal matrix and its vertices in world space.
std::optional<std::string> transform_problem(const mat4& model, const Mesh& mesh);

// A light as the renderers use it, seen through `camera` (a light in the world frame is
// moved to eye space by the view matrix).
std::optional<std::string> light_problem(const Light& light, const Camera& camera);

// A colour's components (r, g, b, a).
std::optional<std::string> color_problem(const vec4& color);

}  // namespace rayster
