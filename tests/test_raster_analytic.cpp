// Tier 2, analytic: the whole rasterizer (make_frame, then raster::Rasterizer) against answers
// computed in the test from the camera's own rays (Camera::pixel_ray) and plain ray/plane and
// ray/triangle algebra: eye depth per pixel, perspective-correct versus affine interpolation,
// and near- and far-plane clipping giving the pixels a ray caster would.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "common/frame.h"
#include "common/scene.h"
#include "raster/clip.h"
#include "raster/raster.h"

using namespace rayster;

namespace {

Scene scene_with(Mesh mesh, CameraSettings camera, int width, int height) {
  Scene scene;
  scene.image.width = width;
  scene.image.height = height;
  scene.camera = camera;
  scene.lights = {Light{}};
  scene.materials = {Material{}};
  Object object;
  object.name = "test mesh";
  object.mesh = std::move(mesh);
  scene.objects.push_back(std::move(object));
  return scene;
}

Mesh triangles(std::vector<vec3> positions, std::vector<uvec3> tris) {
  Mesh m;
  m.positions = std::move(positions);
  m.normals.assign(m.positions.size(), vec3(0.0f, 1.0f, 0.0f));
  m.texcoords.assign(m.positions.size(), vec2(0.0f));
  m.triangles = std::move(tris);
  return m;
}

// A quad as two triangles (0 1 2), (0 2 3).
Mesh quad(vec3 a, vec3 b, vec3 c, vec3 d) {
  return triangles({a, b, c, d}, {{0, 1, 2}, {0, 2, 3}});
}

struct RayHit {
  double t, b1, b2;  // ray parameter (eye depth) and barycentric weights of vertices 1, 2
  double margin;     // smallest barycentric weight: how far inside the triangle
};

// Moller-Trumbore in double, written here independently of the renderers.
std::optional<RayHit> intersect(const Ray& r, glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2) {
  const glm::dvec3 o(r.origin), d(r.direction);
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return std::nullopt;
  const glm::dvec3 s = o - p0;
  const double u = glm::dot(s, p) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det;
  const double t = glm::dot(e2, q) / det;
  return RayHit{t, u, v, std::min({u, v, 1.0 - u - v})};
}

glm::dvec3 blend(const Mesh& m, const Hit& h) {
  const uvec3& t = m.triangles[std::size_t(h.prim)];
  return (1.0 - double(h.b1) - double(h.b2)) * glm::dvec3(m.positions[t[0]]) +
         double(h.b1) * glm::dvec3(m.positions[t[1]]) +
         double(h.b2) * glm::dvec3(m.positions[t[2]]);
}

HitBuffer rasterize(const Scene& scene, Interpolation interp) {
  RenderOptions options;
  options.interp = interp;
  const Frame frame = make_frame(scene, options);
  return raster::rasterize(frame);
}

// A floor (y = -1) seen from above at a grazing angle, the classic receding plane, reaching
// beyond the far plane (its visible far edge is where far-plane clipping cuts it).
Scene floor_scene() {
  CameraSettings cam;
  cam.eye = vec3(0.0f, 0.0f, 5.0f);
  cam.center = vec3(0.0f, -1.0f, 0.0f);
  cam.near = 0.1f;
  cam.far = 100.0f;
  return scene_with(quad({-300.0f, -1.0f, 4.0f}, {300.0f, -1.0f, 4.0f}, {300.0f, -1.0f, -200.0f},
                         {-300.0f, -1.0f, -200.0f}),
                    cam, 160, 120);
}

}  // namespace

TEST_CASE("a receding plane's depth at every pixel is the analytic eye depth", "[raster]") {
  const Scene scene = floor_scene();
  const Camera camera(scene.camera, scene.image.width, scene.image.height);
  const HitBuffer hits = rasterize(scene, Interpolation::Perspective);
  int covered = 0;
  for (int y = 0; y < hits.height; ++y)
    for (int x = 0; x < hits.width; ++x) {
      const Ray r = camera.pixel_ray(x, y);
      // Ray and plane y = -1: t = (-1 - o.y) / d.y; t is the eye depth (d is 1 along the axis).
      const double t = (-1.0 - double(r.origin.y)) / double(r.direction.y);
      const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
      const bool on_floor = r.direction.y < 0.0f && t >= r.tnear && t <= r.tfar && p.z < 4.0;
      const Hit& h = hits.at(x, y);
      INFO("pixel " << x << "," << y << " t " << t);
      if (on_floor != !h.background()) {
        CHECK(std::abs(t - r.tfar) < 1e-4 * r.tfar);  // only a tie at the far plane
        continue;
      }
      if (h.background()) continue;
      ++covered;
      CHECK(std::abs(h.depth - t) <= 2e-5 * t);
    }
  CHECK(covered > 5000);
}

TEST_CASE(
    "perspective-correct weights put a linear attribute exactly where the ray meets the plane",
    "[raster]") {
  // The attribute: the world position itself, blended with the Hit's weights.
  const Scene scene = floor_scene();
  const Camera camera(scene.camera, scene.image.width, scene.image.height);
  const Mesh& mesh = scene.objects[0].mesh;
  double worst_perspective = 0.0, worst_affine = 0.0;
  const HitBuffer perspective = rasterize(scene, Interpolation::Perspective);
  const HitBuffer affine = rasterize(scene, Interpolation::Affine);
  for (int y = 0; y < perspective.height; ++y)
    for (int x = 0; x < perspective.width; ++x) {
      const Hit& h = perspective.at(x, y);
      if (h.background()) continue;
      const Ray r = camera.pixel_ray(x, y);
      const double t = (-1.0 - double(r.origin.y)) / double(r.direction.y);
      const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
      worst_perspective = std::max(worst_perspective, glm::length(blend(mesh, h) - p) / t);
      REQUIRE(!affine.at(x, y).background());
      worst_affine = std::max(worst_affine, glm::length(blend(mesh, affine.at(x, y)) - p) / t);
    }
  CHECK(worst_perspective < 1e-4);
  CHECK(worst_affine > 0.05);  // the seed's warning: screen-space interpolation is wrong here
}

TEST_CASE("affine interpolation is exact on a plane facing the camera", "[raster]") {
  // Every point of a plane parallel to the image plane has the same w, so the perspective
  // correction divides by a constant: both modes give the same weights.
  CameraSettings cam;
  cam.eye = vec3(0.3f, -0.2f, 4.0f);
  cam.center = vec3(0.3f, -0.2f, 0.0f);
  const Scene scene = scene_with(
      quad({-1.2f, -0.9f, 0.0f}, {1.4f, -1.1f, 0.0f}, {1.3f, 1.0f, 0.0f}, {-1.0f, 1.2f, 0.0f}), cam,
      128, 96);
  const Camera camera(scene.camera, scene.image.width, scene.image.height);
  const HitBuffer perspective = rasterize(scene, Interpolation::Perspective);
  const HitBuffer affine = rasterize(scene, Interpolation::Affine);
  int covered = 0;
  for (int y = 0; y < perspective.height; ++y)
    for (int x = 0; x < perspective.width; ++x) {
      const Hit &p = perspective.at(x, y), &a = affine.at(x, y);
      REQUIRE(p.background() == a.background());
      if (p.background()) continue;
      ++covered;
      CHECK(p.prim == a.prim);
      CHECK(std::abs(p.b1 - a.b1) < 1e-5f);
      CHECK(std::abs(p.b2 - a.b2) < 1e-5f);
      const Ray r = camera.pixel_ray(x, y);
      const double t = (0.0 - double(r.origin.z)) / double(r.direction.z);
      const glm::dvec3 q = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
      CHECK(glm::length(blend(scene.objects[0].mesh, a) - q) < 1e-4);
      CHECK(std::abs(a.depth - 4.0f) < 1e-4f);
    }
  CHECK(covered > 3000);
}

namespace {

// Compares the rasterizer's coverage of a one-triangle scene with an analytic ray caster:
// every pixel must agree, except where the ray passes within `tolerance` (in barycentric
// weight) of an edge or within it (relative) of the near or far plane.
void check_against_rays(const Scene& scene, double tolerance) {
  const Camera camera(scene.camera, scene.image.width, scene.image.height);
  const Mesh& mesh = scene.objects[0].mesh;
  const glm::dvec3 p0(mesh.positions[0]), p1(mesh.positions[1]), p2(mesh.positions[2]);
  const HitBuffer hits = rasterize(scene, Interpolation::Perspective);
  int agree = 0, borderline = 0, covered = 0;
  for (int y = 0; y < hits.height; ++y)
    for (int x = 0; x < hits.width; ++x) {
      const Ray r = camera.pixel_ray(x, y);
      const std::optional<RayHit> a = intersect(r, p0, p1, p2);
      const bool ray_hit = a && a->margin >= 0.0 && a->t >= r.tnear && a->t <= r.tfar;
      const bool close =
          a && (std::abs(a->margin) < tolerance || std::abs(a->t - r.tnear) < tolerance * r.tnear ||
                std::abs(a->t - r.tfar) < tolerance * r.tfar);
      const Hit& h = hits.at(x, y);
      if (ray_hit == !h.background()) {
        ++agree;
      } else {
        INFO("pixel " << x << "," << y);
        CHECK(close);
        ++borderline;
      }
      if (h.background()) continue;
      ++covered;
      CHECK(h.prim == 0);  // the original triangle, whichever clipped piece drew it
      CHECK(h.depth >= camera.near() * (1.0f - 1e-5f));
      CHECK(h.depth <= camera.far() * (1.0f + 1e-5f));
      if (a && !close) {
        CHECK(std::abs(h.depth - a->t) <= 1e-4 * a->t);
        CHECK(std::abs(h.b1 - a->b1) < 1e-4);
        CHECK(std::abs(h.b2 - a->b2) < 1e-4);
      }
    }
  CHECK(covered > 500);
  CHECK(borderline <= 4);
  CHECK(agree + borderline == hits.width * hits.height);
}

}  // namespace

TEST_CASE("a triangle crossing the near plane gives the pixels a ray caster would", "[raster]") {
  // The eye at the origin looking down -z, near = 1: vertex 0 is behind the eye, so clipping
  // cuts the triangle into a quadrilateral (two pieces, both still primID 0).
  CameraSettings cam;
  cam.eye = vec3(0.0f);
  cam.center = vec3(0.0f, 0.0f, -1.0f);
  cam.fovy = 60.0f;
  cam.near = 1.0f;
  cam.far = 100.0f;
  const Scene scene = scene_with(
      triangles({{-2.0f, -1.0f, 0.5f}, {2.5f, -1.2f, -3.0f}, {0.3f, 1.5f, -6.0f}}, {{0, 1, 2}}),
      cam, 160, 120);
  {
    const Frame frame = make_frame(scene, RenderOptions{});
    const raster::ClippedPolygon poly =
        raster::clip_triangle(raster::assemble(frame, {0, 0}), raster::guard_band(frame.camera));
    CHECK((poly.clipped & raster::kNear) != 0);
    CHECK(poly.count == 4);
  }
  check_against_rays(scene, 1e-5);
}

TEST_CASE("a triangle crossing the far plane is cut where the ray caster's rays stop", "[raster]") {
  CameraSettings cam;
  cam.eye = vec3(0.0f);
  cam.center = vec3(0.0f, 0.0f, -1.0f);
  cam.near = 0.5f;
  cam.far = 10.0f;
  const Scene scene = scene_with(
      triangles({{-3.0f, -2.0f, -4.0f}, {3.0f, -1.5f, -4.5f}, {0.5f, 6.0f, -25.0f}}, {{0, 1, 2}}),
      cam, 160, 120);
  check_against_rays(scene, 1e-5);
}

TEST_CASE("a triangle entirely behind the eye draws nothing", "[raster]") {
  CameraSettings cam;
  cam.eye = vec3(0.0f);
  cam.center = vec3(0.0f, 0.0f, -1.0f);
  const Scene scene = scene_with(
      triangles({{-1.0f, -1.0f, 2.0f}, {1.0f, -1.0f, 2.0f}, {0.0f, 1.0f, 2.0f}}, {{0, 1, 2}}), cam,
      64, 48);
  const HitBuffer hits = rasterize(scene, Interpolation::Perspective);
  CHECK(std::all_of(hits.object.begin(), hits.object.end(),
                    [](std::int32_t object) { return object == kBackground; }));
}

TEST_CASE(
    "a huge triangle reaching past the guard band still covers exactly the pixels of its rays",
    "[raster]") {
  // Vertices far outside the image and close to the eye: clipped against the guard band.
  CameraSettings cam;
  cam.eye = vec3(0.0f);
  cam.center = vec3(0.0f, 0.0f, -1.0f);
  cam.near = 0.01f;
  const Scene scene =
      scene_with(triangles({{-500.0f, -3.0f, -1.0f}, {400.0f, -2.0f, -1.5f}, {0.2f, 0.3f, -2.0f}},
                           {{0, 1, 2}}),
                 cam, 160, 120);
  check_against_rays(scene, 1e-5);
}
