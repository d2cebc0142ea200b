// camera.h: the pinhole camera both renderers share (seed: "Going back to the pinhole camera").
//
// The matrices are OpenGL's, made with GLM: view = glm::lookAt(eye, center, up) takes world to
// eye space (the eye at the origin looking down -z); projection = glm::perspective takes eye to
// clip space. The ray caster's rays are derived from these same matrices, so the two renderers
// cannot disagree about where a pixel looks.
//
// Image coordinates: x to the right, y down from the top edge; pixel (x, y) covers
// [x, x+1) x [y, y+1) and its centre is (x + 0.5, y + 0.5). OpenGL's window coordinates start at
// the bottom left; the viewport transform here includes that flip, so every "window" point in
// Rayster is in image coordinates, with depth in [0, 1].
#pragma once

#include <string>

#include "common/math.h"
#include "common/scene.h"

namespace rayster {

// A ray in world space. The direction's component along the view axis is 1, so the ray
// parameter t *is* the eye depth, and [tnear, tfar] = [near, far] clips exactly as the
// rasterizer's near and far planes do.
struct Ray {
  vec3 origin;
  vec3 direction;
  float tnear;
  float tfar;
  vec3 at(float t) const { return origin + t * direction; }
};

class Camera {
 public:
  Camera(const CameraSettings& settings, int width, int height);

  const mat4& view() const { return view_; }                        // world -> eye
  const mat4& projection() const { return projection_; }            // eye -> clip
  const mat4& view_projection() const { return view_projection_; }  // world -> clip
  const CameraSettings& settings() const { return settings_; }
  int width() const { return width_; }
  int height() const { return height_; }
  float near() const { return settings_.near; }
  float far() const { return settings_.far; }
  vec3 eye() const { return settings_.eye; }
  vec3 forward() const { return forward_; }  // unit view axis in world space (eye space -z)

  // The viewport transform: NDC [-1, 1]^3 -> window (image x, y; depth in [0, 1]).
  vec3 ndc_to_window(vec3 p_ndc) const;
  vec3 window_to_ndc(vec3 p_window) const;

  // The ray from the eye through image point p_image (a pixel centre is (x + 0.5, y + 0.5)).
  // Its direction is affine in p_image; camera.cpp derives it from the matrices.
  Ray ray(vec2 p_image) const {
    return {settings_.eye, ray_d0_ + p_image.x * ray_dx_ + p_image.y * ray_dy_, settings_.near,
            settings_.far};
  }
  Ray pixel_ray(int x, int y) const { return ray(vec2(x + 0.5f, y + 0.5f)); }

  vec3 world_to_eye(vec3 p_world) const { return vec3(view_ * vec4(p_world, 1.0f)); }
  float eye_depth(vec3 p_world) const { return -world_to_eye(p_world).z; }  // d = -z_eye
  // The eye depth d a z-buffer value stands for: z_ndc = 2 z_w - 1 and, for
  // glm::perspective, z_ndc = -P[2][2] + P[3][2] / d, so d = P[3][2] / (z_ndc + P[2][2])
  // (GLM indexes [column][row]). In double: depth values bunch up near 1.
  double eye_depth_from_window(double z_window) const;
  // World -> window through clip space and the perspective divide.
  vec3 project(vec3 p_world) const;
  // Window (image x, y, depth in [0, 1]) -> world.
  vec3 unproject(vec3 p_window) const;

 private:
  void set_ray_basis();

  CameraSettings settings_;
  int width_, height_;
  mat4 view_, projection_, view_projection_, inverse_view_;
  vec3 forward_;
  vec3 ray_d0_, ray_dx_, ray_dy_;  // ray(p).direction = ray_d0_ + p.x ray_dx_ + p.y ray_dy_
};

// The settings, the derived axes and both matrices.
std::string to_string(const Camera& camera);

}  // namespace rayster
