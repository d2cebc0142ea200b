#include "common/scene_numbers.h"

#include <fmt/core.h>

#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>

namespace rayster {

namespace {

bool finite(const vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const vec4& v) {
  return finite(vec3(v)) && std::isfinite(v.w);
}
bool finite(const mat4& m) {
  for (int c = 0; c < 4; ++c)
    if (!finite(m[c])) return false;
  return true;
}
bool finite(const mat3& m) {
  for (int c = 0; c < 3; ++c)
    if (!finite(m[c])) return false;
  return true;
}
bool within(const vec3& v, float limit) {
  return finite(v) && std::abs(v.x) <= limit && std::abs(v.y) <= limit && std::abs(v.z) <= limit;
}

constexpr const char* kTooLargeOrSmall =
    "too large or too small for float arithmetic: bring the scene's numbers closer to 1";

}  // namespace

std::optional<std::string> camera_problem(const CameraSettings& settings, int width, int height) {
  const Camera camera(settings, width, height);
  // The view matrix is a rotation and a translation: a squared length that overflows or
  // underflows inside glm::lookAt leaves zero rows instead (determinant 0).
  if (!finite(camera.view()) || !(std::abs(glm::determinant(mat3(camera.view())) - 1.0f) < 1e-3f))
    return fmt::format(
        "the view matrix (from eye, center and up) is not finite or not a rotation: {}",
        kTooLargeOrSmall);
  if (!finite(camera.projection()))
    return fmt::format("the projection matrix (from fovy, near and far) is not finite: {}",
                       kTooLargeOrSmall);
  if (!finite(camera.view_projection()) || !finite(camera.forward()))
    return fmt::format("the camera's matrices overflow when combined: {}", kTooLargeOrSmall);
  const int xs[3] = {0, width / 2, width - 1}, ys[3] = {0, height / 2, height - 1};
  for (int x : xs)
    for (int y : ys) {
      const Ray ray = camera.pixel_ray(x, y);
      if (!within(ray.origin, kMaxRayComponent) || !within(ray.direction, kMaxRayComponent) ||
          ray.direction == vec3(0.0f))
        return fmt::format(
            "the ray through pixel ({}, {}) is outside what the ray caster can trace (each "
            "component at most {:g}, direction non-zero): {}",
            x, y, kMaxRayComponent, kTooLargeOrSmall);
    }
  return std::nullopt;
}

std::optional<std::string> transform_problem(const mat4& model, const Mesh& mesh) {
  if (!finite(model))
    return fmt::format("the transform's matrix is not finite: {}", kTooLargeOrSmall);
  const mat3 normal = glm::inverseTranspose(mat3(model));
  if (!finite(normal))
    return fmt::format(
        "the transform's normal matrix (inverse transpose) is not finite: the transform is "
        "singular or {}",
        kTooLargeOrSmall);
  for (const vec3& p : mesh.positions) {
    const vec4 world = model * vec4(p, 1.0f);
    if (!within(vec3(world), kMaxRayComponent))
      return fmt::format("a vertex lands at {} in world space, beyond +-{:g}: {}",
                         to_string(vec3(world)), kMaxRayComponent, kTooLargeOrSmall);
  }
  return std::nullopt;
}

std::optional<std::string> color_problem(const vec4& color) {
  for (int i = 0; i < 4; ++i)
    if (!(std::abs(color[i]) <= kMaxColorComponent))
      return fmt::format("colour component {:g} is beyond +-{:g}", color[i], kMaxColorComponent);
  return std::nullopt;
}

std::optional<std::string> light_problem(const Light& light, const Camera& camera) {
  for (const vec4* c : {&light.ambient, &light.diffuse, &light.specular})
    if (auto problem = color_problem(*c)) return problem;
  const vec4 p_eye =
      light.frame == LightFrame::World ? camera.view() * light.position : light.position;
  if (!finite(p_eye))
    return fmt::format("the light's position in eye space is not finite: {}", kTooLargeOrSmall);
  if (light.directional()) {
    if (!finite(glm::normalize(vec3(p_eye))))
      return fmt::format("the light's direction cannot be normalized: {}", kTooLargeOrSmall);
  } else if (!within(vec3(p_eye) / p_eye.w, kMaxRayComponent)) {
    if (std::abs(light.position.w) == 1.0f)
      return fmt::format("the light's position (in eye space) is beyond +-{:g}: {}",
                         kMaxRayComponent, kTooLargeOrSmall);
    return fmt::format(
        "the light's position x/w, y/w, z/w is beyond +-{:g} (w = {:g} is too close to 0 for "
        "a point light; w = 0 makes a directional light)",
        kMaxRayComponent, light.position.w);
  }
  if (light.spot()) {
    const vec3 d = light.frame == LightFrame::World
                       ? vec3(camera.view() * vec4(light.spot_direction, 0.0f))
                       : light.spot_direction;
    if (!finite(glm::normalize(d)))
      return fmt::format("the spot direction cannot be normalized: {}", kTooLargeOrSmall);
  }
  return std::nullopt;
}

}  // namespace rayster
