// The ray caster against analytic answers: silhouettes, depths, clipping, IDs, the explainer's
// list of crossings, and a pixel's colour worked out by hand from the lighting equation.
//
// Every scene here is built in the test from hand-made meshes (no scene files, no built-in
// shapes), and every expected value comes from geometry done here, never from the code under
// test.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "common/fragment_stage.h"
#include "common/frame.h"
#include "common/scene_loader.h"
#include "raycast/embree_scene.h"
#include "raycast/explain.h"
#include "raycast/raycaster.h"

using namespace rayster;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A camera at the origin looking down -z (world space = eye space), so depths can be read off
// the z coordinates of the geometry.
Scene eye_at_origin_scene(int width, int height, float fovy = 60.0f, float near = 0.5f,
                          float far = 20.0f) {
  Scene scene;
  scene.path = "test";
  scene.image.width = width;
  scene.image.height = height;
  scene.camera.eye = vec3(0.0f);
  scene.camera.center = vec3(0.0f, 0.0f, -1.0f);
  scene.camera.up = vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fovy = fovy;
  scene.camera.near = near;
  scene.camera.far = far;
  Material m;
  m.name = "default";
  scene.materials = {m};
  return scene;
}

// A quad v0 v1 v2 v3 (counter-clockwise seen from the side it faces) as triangles
// 0 = (v0, v1, v2) and 1 = (v0, v2, v3), with its face normal at every vertex.
Mesh quad(vec3 v0, vec3 v1, vec3 v2, vec3 v3) {
  Mesh mesh;
  mesh.positions = {v0, v1, v2, v3};
  const vec3 n = glm::normalize(glm::cross(v1 - v0, v2 - v0));
  mesh.normals = {n, n, n, n};
  mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

// A square at eye depth `depth`, facing the eye, spanning [x0, x1] x [y0, y1].
Mesh facing_square(float depth, float x0, float x1, float y0, float y1) {
  return quad({x0, y0, -depth}, {x1, y0, -depth}, {x1, y1, -depth}, {x0, y1, -depth});
}

// A latitude-longitude sphere with every vertex on the sphere (so the mesh lies inside it):
// `slices` around y, `stacks` from pole to pole, outward winding.
Mesh uv_sphere(vec3 centre, float radius, int slices, int stacks) {
  Mesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const float theta = kPi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2.0f * kPi * float(j) / float(slices);
      const vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                   -std::sin(theta) * std::sin(phi));
      mesh.positions.push_back(centre + radius * n);
      mesh.normals.push_back(n);
      mesh.texcoords.push_back({float(j) / float(slices), 1.0f - float(i) / float(stacks)});
    }
  }
  auto v = [&](int i, int j) { return unsigned(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      // No degenerate triangles at the poles, where a row's vertices coincide.
      if (i != stacks - 1) mesh.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      if (i != 0) mesh.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  }
  return mesh;
}

void add_object(Scene& scene, const std::string& name, Mesh mesh, int material = 0) {
  Object o;
  o.name = name;
  o.material = material;
  o.mesh = std::move(mesh);
  o.source = "test mesh";
  scene.objects.push_back(std::move(o));
}

// The eye-space direction through pixel (x, y)'s centre, worked out from fovy and the aspect
// ratio alone (z = -1), independently of Camera.
vec3 eye_direction(const Scene& s, int x, int y) {
  const float tan_half = std::tan(s.camera.fovy * kPi / 360.0f);
  const float aspect = float(s.image.width) / float(s.image.height);
  return {(2.0f * (float(x) + 0.5f) / float(s.image.width) - 1.0f) * tan_half * aspect,
          (1.0f - 2.0f * (float(y) + 0.5f) / float(s.image.height)) * tan_half, -1.0f};
}

RenderOptions options(int threads = 1, ShadingMode shading = ShadingMode::Phong,
                      CullMode cull = CullMode::None) {
  RenderOptions o;
  o.threads = threads;
  o.shading = shading;
  o.cull = cull;
  return o;
}

raycast::RaycastOptions quiet() {
  raycast::RaycastOptions o;
  o.progress = false;
  return o;
}

}  // namespace

TEST_CASE("a sphere mesh's silhouette matches its analytic projection", "[raycast]") {
  const int slices = 64, stacks = 32;
  const float radius = 1.0f;
  const vec3 centre(0.7f, -0.4f, -5.0f);  // off axis: the silhouette is an ellipse
  Scene scene = eye_at_origin_scene(160, 120, 45.0f);
  add_object(scene, "sphere", uv_sphere(centre, radius, slices, stacks));
  const Frame frame = make_frame(scene, options());
  const HitBuffer hits = raycast::raycast(frame, quiet());

  // The mesh lies between the sphere and the sphere shrunk by the tessellation: no point of a
  // face is farther from its nearest vertex than a cell's diagonal angle.
  const float cell = std::hypot(kPi / float(stacks), 2.0f * kPi / float(slices));
  const float r_inner = radius * std::cos(cell);
  const float d = glm::length(centre);
  const float outer = std::asin(radius / d), inner = std::asin(r_inner / d);
  // Half a pixel, as an angle at the image centre (pixels only get smaller off-centre).
  const float half_pixel = std::atan(std::tan(22.5f * kPi / 180.0f) / 120.0f);

  int inside = 0, outside = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      const float angle = std::acos(
          std::clamp(glm::dot(glm::normalize(eye_direction(scene, x, y)), glm::normalize(centre)),
                     -1.0f, 1.0f));
      const Hit& hit = hits.at(x, y);
      if (angle < inner - half_pixel) {
        ++inside;
        INFO("pixel " << x << "," << y << " inside the disc");
        CHECK(hit.object == 0);
      } else if (angle > outer + half_pixel) {
        ++outside;
        INFO("pixel " << x << "," << y << " outside the disc");
        CHECK(hit.background());
      }
    }
  }
  CHECK(inside > 1000);
  CHECK(outside > 1000);
}

TEST_CASE("a plane facing the camera at a known distance gives Z = that eye depth everywhere",
          "[raycast]") {
  Scene scene = eye_at_origin_scene(80, 60);
  add_object(scene, "wall", facing_square(4.0f, -10.0f, 10.0f, -10.0f, 10.0f));
  const Frame frame = make_frame(scene, options());
  const Framebuffer fb = raycast::render(frame, quiet());
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      INFO("pixel " << x << "," << y);
      REQUIRE(fb.object_id[fb.index(x, y)] == 0);
      REQUIRE(fb.z[fb.index(x, y)] == Approx(4.0f).epsilon(1e-5));
    }
  }
}

TEST_CASE("a tilted plane gives Z = the eye depth where each pixel's ray meets it", "[raycast]") {
  Scene scene = eye_at_origin_scene(80, 60);
  // The plane through (0, 0, -5) with normal n, as a big quad.
  const vec3 p0(0.0f, 0.0f, -5.0f);
  const vec3 n = glm::normalize(vec3(0.3f, 0.5f, 1.0f));
  const vec3 u = glm::normalize(glm::cross(vec3(0, 1, 0), n)), v = glm::cross(n, u);
  const float s = 20.0f;
  add_object(scene, "tilted",
             quad(p0 - s * u - s * v, p0 + s * u - s * v, p0 + s * u + s * v, p0 - s * u + s * v));
  const Frame frame = make_frame(scene, options());
  const Framebuffer fb = raycast::render(frame, quiet());
  for (int y = 0; y < 60; y += 3) {
    for (int x = 0; x < 80; x += 3) {
      // Ray t * d with d.z = -1 meets the plane where dot(t d - p0, n) = 0; its depth is t.
      const vec3 dir = eye_direction(scene, x, y);
      const float t = glm::dot(p0, n) / glm::dot(dir, n);
      INFO("pixel " << x << "," << y);
      REQUIRE(fb.object_id[fb.index(x, y)] == 0);
      CHECK(fb.z[fb.index(x, y)] == Approx(t).epsilon(1e-5));
    }
  }
}

TEST_CASE("a hit's barycentrics and depth put it on its triangle where the pixel's ray meets it",
          "[raycast]") {
  Scene scene = eye_at_origin_scene(48, 36);
  add_object(scene, "ball", uv_sphere({0.2f, -0.1f, -4}, 1.2f, 24, 12));
  const Frame frame = make_frame(scene, options());
  const HitBuffer hits = raycast::raycast(frame, quiet());
  const Mesh& mesh = scene.objects[0].mesh;
  int checked = 0;
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 48; ++x) {
      const Hit& hit = hits.at(x, y);
      if (hit.background()) continue;
      const uvec3 tri = mesh.triangles[std::size_t(hit.prim)];
      const vec3 on_triangle = (1.0f - hit.b1 - hit.b2) * mesh.positions[tri[0]] +
                               hit.b1 * mesh.positions[tri[1]] + hit.b2 * mesh.positions[tri[2]];
      const vec3 on_ray = hit.depth * eye_direction(scene, x, y);  // eye at the origin, d.z = -1
      INFO("pixel " << x << "," << y);
      CHECK(glm::length(on_triangle - on_ray) < 1e-4f);
      CHECK(hit.b1 >= -1e-6f);
      CHECK(hit.b2 >= -1e-6f);
      CHECK(hit.b1 + hit.b2 <= 1.0f + 1e-6f);
      ++checked;
    }
  }
  CHECK(checked > 200);
}

TEST_CASE("surfaces nearer than near or beyond far are absent", "[raycast]") {
  Scene scene = eye_at_origin_scene(40, 30, 60.0f, 1.0f, 10.0f);
  add_object(scene, "before near", facing_square(0.5f, -5, 5, -5, 5));
  add_object(scene, "beyond far", facing_square(15.0f, -50, 50, -50, 50));
  SECTION("with only those two, every pixel is background") {
    const Frame frame = make_frame(scene, options());
    const HitBuffer hits = raycast::raycast(frame, quiet());
    for (std::size_t i = 0; i < hits.size(); ++i) REQUIRE(hits[i].background());
  }
  SECTION("a surface between them is what every pixel sees") {
    add_object(scene, "between", facing_square(5.0f, -20, 20, -20, 20));
    const Frame frame = make_frame(scene, options());
    const HitBuffer hits = raycast::raycast(frame, quiet());
    for (std::size_t i = 0; i < hits.size(); ++i) {
      REQUIRE(hits[i].object == 2);
      REQUIRE(hits[i].depth == Approx(5.0f).epsilon(1e-5));
    }
  }
  SECTION("just inside near and just inside far are kept") {
    Scene edges = eye_at_origin_scene(40, 30, 60.0f, 1.0f, 10.0f);
    add_object(edges, "just past near", facing_square(1.01f, -0.2f, 0.2f, -0.2f, 0.2f));
    add_object(edges, "just before far", facing_square(9.99f, -50, 50, -50, 50));
    const Frame frame = make_frame(edges, options());
    const HitBuffer hits = raycast::raycast(frame, quiet());
    CHECK(hits.at(20, 15).object == 0);
    CHECK(hits.at(0, 0).object == 1);
  }
}

TEST_CASE("objectID and primID name the visible triangle in a scene of overlapping objects",
          "[raycast]") {
  Scene scene = eye_at_origin_scene(64, 64, 60.0f);
  add_object(scene, "back wall", facing_square(8.0f, -20, 20, -20, 20));             // 0
  add_object(scene, "left panel", facing_square(6.0f, -4, 0, -4, 4));                // 1: x < 0
  add_object(scene, "small square", facing_square(4.0f, -0.5f, 0.5f, -0.5f, 0.5f));  // 2
  add_object(scene, "hidden", facing_square(9.0f, -20, 20, -20, 20));                // 3: behind 0
  const Frame frame = make_frame(scene, options());
  const Framebuffer fb = raycast::render(frame, quiet());
  auto id = [&](int x, int y) { return fb.object_id[fb.index(x, y)]; };
  auto prim = [&](int x, int y) { return fb.prim_id[fb.index(x, y)]; };
  auto z = [&](int x, int y) { return fb.z[fb.index(x, y)]; };

  // The square spans tan = 0.5 / 4 = 0.125 of tan(30) = 0.577 half-width: pixels 26..37.
  // Triangle 0 is the lower-right half (x > y in eye space), triangle 1 the upper-left; image
  // rows grow downwards.
  CHECK(id(36, 36) == 2);
  CHECK(prim(36, 36) == 0);
  CHECK(z(36, 36) == Approx(4.0f));
  CHECK(id(27, 27) == 2);
  CHECK(prim(27, 27) == 1);
  CHECK(id(10, 32) == 1);  // left half, outside the square
  CHECK(z(10, 32) == Approx(6.0f));
  // The left panel's diagonal runs from (-4, -4) to (0, 4) at depth 6.
  CHECK(id(4, 4) == 1);
  CHECK(prim(4, 4) == 1);  // left of it
  CHECK(id(20, 60) == 1);
  CHECK(prim(20, 60) == 0);  // right of it
  CHECK(id(54, 10) == 0);    // right half: the back wall
  CHECK(z(54, 10) == Approx(8.0f));
  for (std::int32_t i : fb.object_id) REQUIRE(i != 3);
}

TEST_CASE("explain lists every crossing in increasing t and names the render's nearest hit",
          "[raycast]") {
  Scene scene = eye_at_origin_scene(64, 64, 45.0f);
  add_object(scene, "ball", uv_sphere({0, 0, -5}, 1.0f, 48, 24));    // crossed twice
  add_object(scene, "wall", facing_square(8.0f, -20, 20, -20, 20));  // behind it
  const Frame frame = make_frame(scene, options());
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
  HitBuffer hits;
  (void)raycast::render(embree, quiet(), &hits);

  const raycast::RayExplanation e = raycast::explain_pixel(embree, {34, 30});
  REQUIRE(e.crossings.size() == 3);
  for (std::size_t i = 1; i < e.crossings.size(); ++i)
    CHECK(e.crossings[i - 1].t <= e.crossings[i].t);
  // The ball's mesh lies between the sphere and the sphere shrunk by the tessellation (see
  // the silhouette test), so it is entered between the two spheres' entry points and left
  // between their exit points; then the wall at depth 8.
  const vec3 dir = eye_direction(scene, 34, 30), centre(0, 0, -5);
  const float r_inner = std::cos(std::hypot(kPi / 24.0f, 2.0f * kPi / 48.0f));
  auto sphere_ts = [&](float r) {  // |t dir - centre|^2 = r^2
    const float a = glm::dot(dir, dir), b = glm::dot(dir, centre),
                c = glm::dot(centre, centre) - r * r;
    const float root = std::sqrt(b * b - a * c);
    return std::pair((b - root) / a, (b + root) / a);
  };
  const auto [enter_outer, leave_outer] = sphere_ts(1.0f);
  const auto [enter_inner, leave_inner] = sphere_ts(r_inner);
  CHECK(e.crossings[0].object == 0);
  CHECK(e.crossings[0].front_facing);
  CHECK(e.crossings[0].t >= enter_outer * (1 - 1e-6f));
  CHECK(e.crossings[0].t <= enter_inner * (1 + 1e-6f));
  CHECK(e.crossings[1].object == 0);
  CHECK_FALSE(e.crossings[1].front_facing);
  CHECK(e.crossings[1].t >= leave_inner * (1 - 1e-6f));
  CHECK(e.crossings[1].t <= leave_outer * (1 + 1e-6f));
  CHECK(e.crossings[2].object == 1);
  CHECK(e.crossings[2].t == Approx(8.0f).epsilon(1e-3));

  REQUIRE(e.nearest);
  CHECK(*e.nearest == 0);
  CHECK(e.matches_render);
  const Hit& rendered = hits.at(34, 30);
  CHECK(rendered.object == 0);
  CHECK(rendered.prim == e.crossings[0].prim);
  CHECK(rendered.depth == Approx(e.crossings[0].t));
  REQUIRE(e.shading);

  const std::string text = raycast::to_string(e, frame);
  CHECK(text.find("1. Send ray from eye through pixel centre") != std::string::npos);
  CHECK(text.find("2. Intersect ray with each object") != std::string::npos);
  CHECK(text.find("3. Select nearest intersection") != std::string::npos);
  CHECK(text.find("Shading") != std::string::npos);
  const nlohmann::json j = raycast::to_json(e, frame);
  CHECK(j["crossings"].size() == 3);
  CHECK(j["nearest"] == 0);
  CHECK(j["crossings"][0]["prim"] == rendered.prim);
}

TEST_CASE("with --cull back the explainer marks back faces culled and the nearest is behind them",
          "[raycast]") {
  Scene scene = eye_at_origin_scene(32, 32, 45.0f);
  // A square turned away from the eye (clockwise as seen from it) in front of a wall.
  add_object(scene, "turned away", quad({-1, -1, -3}, {-1, 1, -3}, {1, 1, -3}, {1, -1, -3}));
  add_object(scene, "wall", facing_square(6.0f, -20, 20, -20, 20));
  const ivec2 pixel{18, 14};  // off the square's diagonal (x = y), so no tie
  {
    const Frame frame = make_frame(scene, options());
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
    const raycast::RayExplanation e = raycast::explain_pixel(embree, pixel);
    REQUIRE(e.crossings.size() == 2);
    CHECK_FALSE(e.crossings[0].front_facing);
    REQUIRE(e.nearest);
    CHECK(*e.nearest == 0);
    CHECK(e.render_hit.object == 0);
  }
  {
    const Frame frame = make_frame(scene, options(1, ShadingMode::Phong, CullMode::Back));
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
    const raycast::RayExplanation e = raycast::explain_pixel(embree, pixel);
    REQUIRE(e.crossings.size() == 2);
    CHECK(e.crossings[0].culled);
    REQUIRE(e.nearest);
    CHECK(*e.nearest == 1);
    CHECK(e.render_hit.object == 1);
    CHECK(e.matches_render);
    const HitBuffer hits = raycast::raycast(frame, quiet());
    for (std::size_t i = 0; i < hits.size(); ++i) REQUIRE(hits[i].object == 1);
  }
}

TEST_CASE("a pixel's colour equals the lighting equation evaluated by hand", "[raycast]") {
  SECTION("directional light at 45 degrees, viewer at infinity, in every shading mode") {
    Scene scene = eye_at_origin_scene(40, 30);
    Material m;
    m.name = "test";
    m.emission = {0.05f, 0.02f, 0.01f, 1};
    m.ambient = {0.2f, 0.3f, 0.4f, 1};
    m.diffuse = {0.3f, 0.4f, 0.5f, 0.75f};
    m.specular = {0.2f, 0.2f, 0.2f, 1};
    m.shininess = 10;
    scene.materials.push_back(m);
    Light light;
    light.position = {0, 1, 1, 0};  // world = eye here: VP = (0, 1, 1) / sqrt 2
    light.ambient = {0.1f, 0.1f, 0.1f, 1};
    light.diffuse = {1.0f, 0.9f, 0.8f, 1};
    light.specular = {1, 1, 1, 1};
    scene.lights = {light};
    add_object(scene, "wall", facing_square(3.0f, -10, 10, -10, 10), 1);
    // n = (0, 0, 1), V = (0, 0, 1): n.VP = cos 45, h halfway between: n.h = cos 22.5.
    const float n_vp = std::cos(kPi / 4.0f), n_h = std::cos(kPi / 8.0f);
    const float global = 0.2f;  // OpenGL's default A_global
    vec3 expected;
    for (int c = 0; c < 3; ++c) {
      expected[c] = m.emission[c] + m.ambient[c] * global + m.ambient[c] * light.ambient[c] +
                    n_vp * m.diffuse[c] * light.diffuse[c] +
                    std::pow(n_h, m.shininess) * m.specular[c] * light.specular[c];
    }
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
      const Frame frame = make_frame(scene, options(1, mode));
      const Framebuffer fb = raycast::render(frame, quiet());
      const vec4 got = fb.color[fb.index(13, 21)];
      INFO("shading " << to_string(mode));
      CHECK(got.x == Approx(expected.x).epsilon(1e-5));
      CHECK(got.y == Approx(expected.y).epsilon(1e-5));
      CHECK(got.z == Approx(expected.z).epsilon(1e-5));
      CHECK(got.w == Approx(0.75f));
      const vec3 n = fb.normal[fb.index(13, 21)];
      CHECK(n.z == Approx(1.0f));
    }
  }
  SECTION("attenuated spotlight at the eye, local viewer, on the axis pixel") {
    Scene scene = eye_at_origin_scene(65, 65);  // odd size: pixel (32, 32) looks along -z
    scene.light_model.local_viewer = true;
    Material m;
    m.name = "test";
    m.ambient = {0.2f, 0.2f, 0.2f, 1};
    m.diffuse = {0.6f, 0.5f, 0.4f, 1};
    m.specular = {0.3f, 0.3f, 0.3f, 1};
    m.shininess = 20;
    scene.materials.push_back(m);
    Light light;
    light.position = {0, 0, 0, 1};
    light.ambient = {0.2f, 0.2f, 0.2f, 1};
    light.constant_attenuation = 1;
    light.linear_attenuation = 0.5f;
    light.quadratic_attenuation = 0.25f;
    light.spot_direction = {0, 0.2f, -1};
    light.spot_cutoff = 30;
    light.spot_exponent = 2;
    scene.lights = {light};
    add_object(scene, "wall", facing_square(3.0f, -10, 10, -10, 10), 1);
    // P = (0, 0, -3): r = 3; VP = V = h = n = (0, 0, 1).
    const float att = 1.0f / (1.0f + 0.5f * 3.0f + 0.25f * 9.0f);
    const float c = 1.0f / std::sqrt(1.0f + 0.04f);  // (-VP) . normalize(spot direction)
    const float spot = c * c;                        // exponent 2, inside the 30 degree cone
    vec3 expected;
    for (int k = 0; k < 3; ++k) {
      expected[k] =
          m.ambient[k] * 0.2f + att * spot * (m.ambient[k] * 0.2f + m.diffuse[k] + m.specular[k]);
    }
    const Frame frame = make_frame(scene, options());
    const Framebuffer fb = raycast::render(frame, quiet());
    const vec4 got = fb.color[fb.index(32, 32)];
    CHECK(got.x == Approx(expected.x).epsilon(1e-4));
    CHECK(got.y == Approx(expected.y).epsilon(1e-4));
    CHECK(got.z == Approx(expected.z).epsilon(1e-4));
  }
}

TEST_CASE("renders are bit-identical for 1 and 2 threads", "[raycast]") {
  Scene scene = eye_at_origin_scene(320, 240, 50.0f);
  add_object(scene, "big ball", uv_sphere({0.3f, 0, -6}, 2.0f, 256, 128));
  add_object(scene, "small ball", uv_sphere({-1.2f, 0.5f, -4.5f}, 0.8f, 64, 32));
  add_object(scene, "wall", facing_square(9.0f, -20, 20, -20, 20));
  Light light;
  light.position = {1, 2, 3, 1};
  scene.lights = {light};

  auto render = [&](int threads) {
    const Frame frame = make_frame(scene, options(threads));
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
    return raycast::render(embree, quiet());
  };
  const Framebuffer a = render(1), b = render(2);
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  CHECK(same(a.color, b.color));
  CHECK(same(a.z, b.z));
  CHECK(same(a.object_id, b.object_id));
  CHECK(same(a.prim_id, b.prim_id));
  CHECK(same(a.normal, b.normal));
}

TEST_CASE("explain agrees with the render for a ray through a shared edge", "[raycast]") {
  // Pixel (40, 23) of a square image looks along x = y, the diagonal shared by the square's
  // two triangles: Embree may report either triangle, or both at the same depth.
  Scene scene = eye_at_origin_scene(64, 64, 60.0f);
  add_object(scene, "wall", facing_square(5.0f, -10, 10, -10, 10));
  for (bool robust : {false, true}) {
    const Frame frame = make_frame(scene, options());
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, robust));
    HitBuffer hits;
    (void)raycast::render(embree, quiet(), &hits);
    const raycast::RayExplanation e = raycast::explain_pixel(embree, {40, 23});
    INFO("robust " << robust);
    REQUIRE(e.nearest);
    CHECK(e.matches_render);
    CHECK(e.crossings[*e.nearest].prim == hits.at(40, 23).prim);
    CHECK(e.crossings[*e.nearest].t == Approx(5.0f));
    CHECK(e.tie == (e.crossings.size() == 2));
  }
}
