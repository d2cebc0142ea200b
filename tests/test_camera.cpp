// Camera: the ray caster's rays and the rasterizer's projection come from the same matrices.
#include <catch2/catch.hpp>

#include "common/camera.h"

using namespace rayster;

namespace {
CameraSettings tilted_camera() {
  CameraSettings s;
  s.eye = {3.0f, 2.0f, 6.0f};
  s.center = {-0.5f, 0.25f, 0.0f};
  s.up = {0.1f, 1.0f, 0.0f};
  s.fovy = 50.0f;
  s.near = 0.5f;
  s.far = 40.0f;
  return s;
}
}  // namespace

TEST_CASE("a world point projected to pixel (x, y) lies on that pixel's ray at t = its eye depth",
          "[camera]") {
  const Camera camera(tilted_camera(), 320, 200);
  const vec3 points[] = {
      {0, 0, 0}, {1.5f, -0.5f, 0.5f}, {-2, 1, -3}, {0.3f, 2.2f, 1.7f}, {-1, -1, 2}};
  for (vec3 p_world : points) {
    const vec3 p_window = camera.project(p_world);
    REQUIRE(p_window.x > 0);
    REQUIRE(p_window.x < 320);
    REQUIRE(p_window.y > 0);
    REQUIRE(p_window.y < 200);
    const Ray ray = camera.ray(vec2(p_window));
    const float d = camera.eye_depth(p_world);
    const vec3 q = ray.at(d);
    CHECK(glm::length(q - p_world) < 1e-4f * glm::length(p_world - camera.eye()));
  }
}

TEST_CASE("ray directions have component 1 along the view axis, so t is eye depth", "[camera]") {
  const Camera camera(tilted_camera(), 64, 48);
  const vec3 axis = glm::normalize(tilted_camera().center - tilted_camera().eye);
  for (int y : {0, 17, 47})
    for (int x : {0, 31, 63}) {
      const Ray ray = camera.pixel_ray(x, y);
      CHECK(glm::dot(ray.direction, axis) == Approx(1.0f).epsilon(1e-6));
      CHECK(ray.origin == tilted_camera().eye);
      CHECK(ray.tnear == 0.5f);
      CHECK(ray.tfar == 40.0f);
    }
}

TEST_CASE("the image centre looks along the view axis; row 0 is the top of the image", "[camera]") {
  CameraSettings s;  // eye (0, 0, 5) looking at the origin, up +y
  const Camera camera(s, 100, 50);
  const Ray centre = camera.ray({50.0f, 25.0f});
  CHECK(centre.direction.x == Approx(0.0f).margin(1e-7));
  CHECK(centre.direction.y == Approx(0.0f).margin(1e-7));
  CHECK(centre.direction.z == Approx(-1.0f));
  // The top row looks up (+y); column 0 looks left (-x).
  CHECK(camera.pixel_ray(50, 0).direction.y > 0.0f);
  CHECK(camera.pixel_ray(0, 25).direction.x < 0.0f);
  // tan(fovy/2) at the top edge of the image, for a 45 degree field of view.
  CHECK(camera.ray({50.0f, 0.0f}).direction.y == Approx(std::tan(glm::radians(22.5f))));
  CHECK(camera.ray({0.0f, 25.0f}).direction.x == Approx(-2.0f * std::tan(glm::radians(22.5f))));
}

TEST_CASE("the viewport maps NDC corners to image corners with y flipped and depth to [0, 1]",
          "[camera]") {
  const Camera camera(CameraSettings{}, 640, 480);
  CHECK(camera.ndc_to_window({-1, 1, -1}) == vec3(0, 0, 0));
  CHECK(camera.ndc_to_window({1, -1, 1}) == vec3(640, 480, 1));
  CHECK(camera.ndc_to_window({0, 0, 0}) == vec3(320, 240, 0.5f));
  const vec3 w{123.25f, 77.5f, 0.25f};
  const vec3 back = camera.ndc_to_window(camera.window_to_ndc(w));
  CHECK(back.x == Approx(w.x));
  CHECK(back.y == Approx(w.y));
  CHECK(back.z == Approx(w.z));
}

TEST_CASE("a point on the near plane has window depth 0, on the far plane 1", "[camera]") {
  CameraSettings s;
  s.near = 1.0f;
  s.far = 10.0f;
  const Camera camera(s, 10, 10);
  CHECK(camera.project({0, 0, 4}).z == Approx(0.0f).margin(1e-6));   // eye depth 1
  CHECK(camera.project({0, 0, -5}).z == Approx(1.0f).margin(1e-6));  // eye depth 10
  const vec3 p = camera.unproject({3.0f, 7.0f, 0.5f});
  const vec3 again = camera.project(p);
  CHECK(again.x == Approx(3.0f).epsilon(1e-4));
  CHECK(again.y == Approx(7.0f).epsilon(1e-4));
}

TEST_CASE("a z-buffer value turns back into the eye depth it was made from", "[camera]") {
  CameraSettings s;  // eye at (0, 0, 5) looking down -z: eye depth = 5 - z
  s.near = 0.5f;
  s.far = 40.0f;
  const Camera camera(s, 10, 10);
  // The projection matrix is float, so its entries carry float rounding (about 1e-7, which the
  // far plane amplifies by f / n): hence 2e-6, not double precision.
  CHECK(camera.eye_depth_from_window(0.0) == Approx(0.5).epsilon(2e-6));   // the near plane
  CHECK(camera.eye_depth_from_window(1.0) == Approx(40.0).epsilon(2e-6));  // the far plane
  for (double d : {0.7, 2.0, 5.0, 13.0, 39.0}) {
    // Window z of eye depth d, written out from glm::perspective's z row by hand.
    const double n = 0.5, f = 40.0;
    const double z_ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * d);
    CHECK(camera.eye_depth_from_window(0.5 * z_ndc + 0.5) == Approx(d).epsilon(1e-5));
  }
}
