#include "common/camera.h"

#include <fmt/core.h>

namespace rayster {

// lecture 02: the projective transform
Camera::Camera(const CameraSettings& settings, int width, int height)
    : settings_(settings), width_(width), height_(height) {
  view_ = glm::lookAt(settings.eye, settings.center, settings.up);
  projection_ = glm::perspective(glm::radians(settings.fovy), float(width) / float(height),
                                 settings.near, settings.far);
  view_projection_ = projection_ * view_;
  inverse_view_ = glm::inverse(view_);
  // Eye space looks down -z; in world space that is the inverse view's -z column.
  forward_ = glm::normalize(-vec3(inverse_view_[2]));
  set_ray_basis();
}

// glViewport(0, 0, width, height) maps NDC x, y in [-1, 1] to [0, width] x [0, height] with
// y up and glDepthRange(0, 1) maps z to [0, 1]; the image's rows count from the top, so y flips.
// lecture 03: the viewport transform
vec3 Camera::ndc_to_window(vec3 p_ndc) const {
  return {(p_ndc.x + 1.0f) * 0.5f * float(width_), (1.0f - p_ndc.y) * 0.5f * float(height_),
          (p_ndc.z + 1.0f) * 0.5f};
}

vec3 Camera::window_to_ndc(vec3 p_window) const {
  return {p_window.x / float(width_) * 2.0f - 1.0f, 1.0f - p_window.y / float(height_) * 2.0f,
          p_window.z * 2.0f - 1.0f};
}

// Seed, "Going back to the pinhole camera": send a ray from the eye point (COP) C through the
// pixel centre P_ij. The direction is read off the projection matrix itself: on the plane
// z_eye = -1 a perspective projection has w_clip = 1, so x_ndc = P[0][0] x - P[2][0] and
// y_ndc = P[1][1] y - P[2][1] (GLM indexes [column][row]); solving for x and y gives the eye-space
// point the pixel centre sees at eye depth 1. With z = -1 that direction has component 1 along
// the view axis, so the ray parameter t is the eye depth.
//
// Every step (window -> NDC, NDC -> eye, eye -> world) is affine in the image point, so the
// camera works the direction out once, in double, as d(p) = d0 + p.x dx + p.y dy, and each ray
// costs six multiply-adds.
// lecture 01: send ray from eye point (COP), C, through P_ij
void Camera::set_ray_basis() {
  const glm::dmat4 P(projection_);
  const glm::dmat3 R(inverse_view_);  // eye -> world; the view is rigid: still 1 along the axis
  // x_ndc = 2 p.x / width - 1 and y_ndc = 1 - 2 p.y / height (window_to_ndc).
  const glm::dvec3 d_eye0{(P[2][0] - 1.0) / P[0][0], (P[2][1] + 1.0) / P[1][1], -1.0};
  ray_d0_ = vec3(R * d_eye0);
  ray_dx_ = vec3(R[0] * (2.0 / (double(width_) * P[0][0])));
  ray_dy_ = vec3(R[1] * (-2.0 / (double(height_) * P[1][1])));
}

double Camera::eye_depth_from_window(double z_window) const {
  const double z_ndc = 2.0 * z_window - 1.0;
  return double(projection_[3][2]) / (z_ndc + double(projection_[2][2]));
}

vec3 Camera::project(vec3 p_world) const {
  vec4 p_clip = view_projection_ * vec4(p_world, 1.0f);
  return ndc_to_window(vec3(p_clip) / p_clip.w);
}

vec3 Camera::unproject(vec3 p_window) const {
  vec4 q = glm::inverse(view_projection_) * vec4(window_to_ndc(p_window), 1.0f);
  return vec3(q) / q.w;
}

std::string to_string(const Camera& c) {
  const CameraSettings& s = c.settings();
  std::string out = fmt::format(
      "camera: eye {} center {} up {}\n"
      "  fovy {:g} deg, aspect {}x{} = {:.6g}, near {:g}, far {:g}\n"
      "  view axis (world) {}\n",
      to_string(s.eye), to_string(s.center), to_string(s.up), s.fovy, c.width(), c.height(),
      float(c.width()) / float(c.height()), s.near, s.far, to_string(c.forward()));
  out += "  view (world -> eye, glm::lookAt):\n" + to_string(c.view(), "    ");
  out += "  projection (eye -> clip, glm::perspective):\n" + to_string(c.projection(), "    ");
  return out;
}

}  // namespace rayster
