// `rayster gl` as a student runs it (built only with OSMesa): its AOVs are right (IDs checked
// against the scene's own triangles, projected with the common camera), --verbose names the
// GL implementation, and bad input gets one message, exit code 2 and no files.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/camera.h"
#include "common/hit.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "tests/cli_support.h"

namespace {

using namespace rayster;
using namespace rayster::testing;

const std::string kOverlap = std::string(RAYSTER_SOURCE_DIR) + "/scenes/overlap.json";

// Signed distance-like edge function of image point p against edge a -> b.
double edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// How far (in pixels) p lies outside triangle abc (0 inside).
double outside_px(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 p) {
  const double area = edge(a, b, c);
  const glm::dvec2 v[3] = {a, b, c};
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 e0 = v[k], e1 = v[(k + 1) % 3];
    const double len = glm::length(e1 - e0);
    const double e = edge(e0, e1, p) * (area < 0 ? -1.0 : 1.0);  // > 0 inside
    if (e < 0 && len > 0) worst = std::max(worst, -e / len);
  }
  return worst;
}

}  // namespace

TEST_CASE("rayster gl's IDs name the triangle under each pixel of overlap.json", "[gl]") {
  TempDir dir;
  const Run r =
      run_rayster(dir, "gl \"" + kOverlap + "\" --shading gouraud -o out.png --aov out.exr");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Framebuffer fb = read_exr(dir / "out.exr");
  const Scene scene = load_scene(kOverlap);
  REQUIRE(fb.width == scene.image.width);
  const Camera camera(scene.camera, fb.width, fb.height);

  int seen[3] = {0, 0, 0};
  std::size_t outside = 0, depth_off = 0, background_bad = 0, normal_bad = 0;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const std::size_t i = fb.index(x, y);
      const int o = fb.object_id[i];
      if (o == kBackground) {
        background_bad +=
            fb.prim_id[i] != kBackground || !std::isinf(fb.z[i]) || fb.color[i].w != 0.0f;
        continue;
      }
      REQUIRE(o >= 0);
      REQUIRE(o < 3);
      const Object& obj = scene.objects[std::size_t(o)];
      REQUIRE(fb.prim_id[i] >= 0);
      REQUIRE(std::size_t(fb.prim_id[i]) < obj.mesh.triangle_count());
      ++seen[o];
      // The named triangle, projected with the common camera, covers the pixel centre (up to
      // GL's 1/256-pixel vertex snapping), and its plane is at GL's eye depth there.
      const uvec3 t = obj.mesh.triangles[std::size_t(fb.prim_id[i])];
      glm::dvec3 w[3];
      glm::dvec3 p_world[3];
      for (int k = 0; k < 3; ++k) {
        p_world[k] = glm::dvec3(vec3(obj.model * vec4(obj.mesh.positions[t[k]], 1.0f)));
        w[k] = glm::dvec3(camera.project(vec3(p_world[k])));
      }
      const glm::dvec2 c(x + 0.5, y + 0.5);
      if (outside_px(glm::dvec2(w[0]), glm::dvec2(w[1]), glm::dvec2(w[2]), c) > 0.01) ++outside;
      // Eye depth at the pixel: where the pixel's ray meets the triangle's plane.
      const Ray ray = camera.pixel_ray(x, y);
      const glm::dvec3 n = glm::cross(p_world[1] - p_world[0], p_world[2] - p_world[0]);
      const double tr =
          glm::dot(n, p_world[0] - glm::dvec3(ray.origin)) / glm::dot(n, glm::dvec3(ray.direction));
      if (std::abs(tr - fb.z[i]) > 1e-4 * tr + 0.01 * 0.05) ++depth_off;
      normal_bad += std::abs(glm::length(fb.normal[i]) - 1.0f) > 1e-4f;
    }
  CHECK(seen[0] > 1000);  // cube, sphere and torus all visible
  CHECK(seen[1] > 1000);
  CHECK(seen[2] > 300);
  CHECK(outside == 0);
  CHECK(depth_off < 10);  // grazing pixels may move by the snapping's depth gradient
  CHECK(background_bad == 0);
  CHECK(normal_bad == 0);
}

TEST_CASE("rayster gl --verbose names the OpenGL implementation", "[gl]") {
  TempDir dir;
  const Run r = run_rayster(dir, "gl --size 64x48 --verbose -o out.png");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("GL_RENDERER: ") != std::string::npos);
  CHECK(r.out.find("GL_VERSION: ") != std::string::npos);
  CHECK(fs::file_size(dir.path / "out.png") > 0);
}

TEST_CASE("rayster gl refuses bad input with one message, exit 2 and no files", "[gl]") {
  check_refused("gl no-such-scene.json -o out.png", "no-such-scene.json");
  check_refused("gl -o out.jpg", ".png");
  check_refused("gl --size 0x10 -o out.png", "--size");
  check_refused("gl --shading wobbly -o out.png", "--shading");
  check_refused("gl --explain 3,4", "--explain");
  check_refused("gl", "-o");
}

TEST_CASE("rayster gl refuses a scene with more lights than GL has", "[gl]") {
  TempDir scenes("gl-lights");
  std::string lights;
  for (int i = 0; i < 9; ++i)
    lights += std::string(i ? "," : "") + "{ \"position\": [0, 0, 1, 0] }";
  {
    std::ofstream f(scenes / "nine.json");
    f << "{ \"lights\": [" << lights
      << "], \"objects\": [ { \"shape\": { \"type\": \"cube\" } } ] }";
  }
  // The message names the file and the place, then the problem.
  check_refused("gl \"" + (scenes / "nine.json") + "\" -o out.png", "nine.json: /lights:");
  check_refused("gl \"" + (scenes / "nine.json") + "\" -o out.png", "GL_MAX_LIGHTS");
}

TEST_CASE("rayster compare --with-gl writes three pairwise reports and classifies GL's snapping",
          "[gl]") {
  TempDir dir;
  const std::string scene = std::string(RAYSTER_SOURCE_DIR) + "/scenes/seed_block.json";
  const Run r = run_rayster(dir, "compare \"" + scene + "\" --shading gouraud --with-gl --out out");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json pairs = nlohmann::json::parse(read_text(dir.path / "out/pairs.json"));
  REQUIRE(pairs["pairs"].size() == 3);
  CHECK(pairs["pairs"][0]["pair"] == "raycast-raster");
  for (const char* pair : {"raycast-gl", "raster-gl"}) {
    const nlohmann::json rep =
        nlohmann::json::parse(read_text(dir.path / "out" / pair / "report.json"));
    CHECK(rep["verdict"] == "agree");
    REQUIRE(rep["known_differences"].size() >= 1);
    CHECK(rep["known_differences"][0]["key"] == "vertex_snapping");
    CHECK(rep["tolerances"]["edge_tie_px"].get<double>() == Approx(1.0 / 256.0));
  }
  CHECK(r.out.find("by design: vertex_snapping") != std::string::npos);
  CHECK(r.out.find("raster-gl") != std::string::npos);
}
